// The planner's logic without widgets: parameters validated as typed with the field
// named, the LSFE coverage and the sub-pixel phases of a plan.
#include "ui/planner/plan_preview.h"
#include "ui/planner/plan_statistics.h"
#include "ui/planner/planner_model.h"

#include <QtTest>

using namespace starbench;
using namespace starbench::ui;

class PlannerModelTest : public QObject {
    Q_OBJECT

private slots:
    void rejectsAnInvalidCountWithTheFieldNamed()
    {
        PlannerModel model{PlanInstrument{}};
        QVERIFY(model.isValid());
        QVERIFY(!model.setText(QStringLiteral("te_single.positions"), QStringLiteral("0")));
        QVERIFY2(model.error(QStringLiteral("te_single.positions")).contains(QStringLiteral("te_single.positions")),
                 qPrintable(model.error(QStringLiteral("te_single.positions"))));
        QVERIFY(!model.validParameters());
        QVERIFY(model.errors().join(QLatin1Char(' ')).contains(QStringLiteral("te_single.positions")));

        QVERIFY(!model.setText(QStringLiteral("te_single.positions"), QStringLiteral("12x")));
        QVERIFY(model.error(QStringLiteral("te_single.positions")).contains(QStringLiteral("not a whole number")));

        QVERIFY(model.setText(QStringLiteral("te_single.positions"), QStringLiteral("150")));
        const auto parameters = model.validParameters();
        QVERIFY(parameters);
        QCOMPARE(parameters->te_single.positions, 150);
    }

    void marksEveryInvalidFieldWithItsOwnReason()
    {
        PlannerModel model{PlanInstrument{}};
        model.setText(QStringLiteral("te_single.captures"), QStringLiteral("-5"));
        model.setText(QStringLiteral("te_single.field_fraction"), QStringLiteral("1.5"));
        // core/plan's refusal in the one shape, placed by its key path.
        QCOMPARE(model.error(QStringLiteral("te_single.captures")),
                 QStringLiteral("plan: parameters.te_single.captures: expected at least 2 (temporal error is the spread "
                                "of a position's centroids), got -5"));
        QCOMPARE(model.error(QStringLiteral("te_single.field_fraction")),
                 QStringLiteral("plan: parameters.te_single.field_fraction: expected a number in 0 .. 1 (0 excluded), "
                                "got 1.5"));
        QCOMPARE(model.errors().size(), 2);
    }

    void aRouteTooLongForItsCellNamesStepsPerRoute()
    {
        PlannerModel model{PlanInstrument{}};
        model.setProcedure(Procedure::Hsfe);
        QVERIFY(!model.setText(QStringLiteral("hsfe.steps_per_route"), QStringLiteral("5000")));
        QVERIFY(model.error(QStringLiteral("hsfe.steps_per_route"))
                    .startsWith(QStringLiteral("plan: parameters.hsfe.steps_per_route: expected short enough for a "
                                               "route to fit in its third of the region")));
        QVERIFY(!model.isValid());
    }

    // The rate list as --param reads it: a bad entry is named by its position and text,
    // a rate beyond core/plan's limit by its index and value; neither reaches a plan.
    void rateListIsReadEntryByEntry()
    {
        PlannerModel model{PlanInstrument{}};
        model.setProcedure(Procedure::Rate);
        const QString key = QStringLiteral("rate.rates_deg_s");
        QCOMPARE(model.text(key), QStringLiteral("0.05, 0.1, 0.2, 0.5, 1, 2, 5"));
        QVERIFY(model.setText(key, QStringLiteral("0.5, 2")));
        QCOMPARE(model.validParameters()->rate.rates_deg_s, (std::vector<double>{0.5, 2.0}));

        QVERIFY(!model.setText(key, QStringLiteral("0.5, fast, 2")));
        QCOMPARE(model.error(key), QStringLiteral("entry 2 of 3, \"fast\", is not a number"));
        QVERIFY(!model.validParameters());
        QCOMPARE(model.errors(), QStringList{QStringLiteral("rate.rates_deg_s: entry 2 of 3, \"fast\", is not a number")});

        QVERIFY(!model.setText(key, QStringLiteral("0.5, 2, 500")));
        QVERIFY2(model.error(key).startsWith(QStringLiteral("plan: parameters.rate.rates_deg_s[2]: expected a number in")),
                 qPrintable(model.error(key)));
        QVERIFY(model.error(key).endsWith(QStringLiteral("got 500")));
        QCOMPARE(model.errors().size(), 1);  // the list's own field, not a plan-wide refusal
        QVERIFY(!model.validParameters());

        QVERIFY(model.setText(key, QStringLiteral("0.3,3")));
        QCOMPARE(model.validParameters()->rate.rates_deg_s, (std::vector<double>{0.3, 3.0}));
    }

    void rateAxesNeedAtLeastOne()
    {
        PlannerModel model{PlanInstrument{}};
        model.setProcedure(Procedure::Rate);
        const QString key = QStringLiteral("rate.axes");
        QCOMPARE(model.text(key), QStringLiteral("azimuth, tilt, both"));
        QVERIFY(!model.setText(key, QString()));
        QCOMPARE(model.error(key), QStringLiteral("choose at least one axis"));
        QVERIFY(!model.validParameters());
        QVERIFY(!model.setText(key, QStringLiteral("tilt, tilt")));
        QVERIFY2(model.error(key).contains(QStringLiteral("rate.axes[1]")), qPrintable(model.error(key)));
        QVERIFY(model.setText(key, QStringLiteral("tilt, both")));
        QCOMPARE(model.validParameters()->rate.axes, (std::vector<RateAxis>{RateAxis::Tilt, RateAxis::Both}));
    }

    // A plan's lists come back as the planner shows them, and a bad setpoint is named too.
    void listsLoadFromParametersAndASetpointIsNamed()
    {
        PlannerModel model{PlanInstrument{}};
        PlanParameters p;
        p.procedure = Procedure::Rate;
        p.rate.rates_deg_s = {0.25, 4.0};
        p.rate.axes = {RateAxis::Azimuth};
        model.setParameters(p);
        QCOMPARE(model.text(QStringLiteral("rate.rates_deg_s")), QStringLiteral("0.25, 4"));
        QCOMPARE(model.text(QStringLiteral("rate.axes")), QStringLiteral("azimuth"));
        QCOMPARE(model.validParameters()->rate.axes, std::vector<RateAxis>{RateAxis::Azimuth});

        model.setProcedure(Procedure::Thermal);
        const QString setpoints = QStringLiteral("thermal.setpoints_c");
        QVERIFY(!model.setText(setpoints, QStringLiteral("20, 30, hot")));
        QCOMPARE(model.error(setpoints), QStringLiteral("entry 3 of 3, \"hot\", is not a number"));
        QVERIFY(!model.setText(setpoints, QStringLiteral("20, 2000")));
        QVERIFY2(model.error(setpoints).contains(QStringLiteral("thermal.setpoints_c[1]")), qPrintable(model.error(setpoints)));
        QVERIFY(!model.isValid());
    }

    void anInvalidFieldOfAnUnusedPartIsMarkedButDoesNotBlock()
    {
        PlannerModel model{PlanInstrument{}};
        model.setProcedure(Procedure::TeSingle);
        QVERIFY(!model.setText(QStringLiteral("lsfe.region_fraction"), QStringLiteral("2")));
        QVERIFY(!model.error(QStringLiteral("lsfe.region_fraction")).isEmpty());
        QVERIFY(model.isValid());
        model.setProcedure(Procedure::Acceptance);
        QVERIFY(!model.isValid());
    }

    void acceptsAFractionAsTyped()
    {
        PlannerModel model{PlanInstrument{}};
        QVERIFY(model.setText(QStringLiteral("hsfe.step_pixel_fraction"), QStringLiteral("1/3")));
        QCOMPARE(model.validParameters()->hsfe.step_pixel_fraction, 1.0 / 3.0);
        QVERIFY(!model.setText(QStringLiteral("hsfe.step_pixel_fraction"), QStringLiteral("1/0")));
    }

    void unknownFieldIsRefusedByName()
    {
        PlannerModel model{PlanInstrument{}};
        try {
            model.setText(QStringLiteral("lsfe.nonsense"), QStringLiteral("1"));
            QFAIL("no exception");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("lsfe.nonsense")));
        }
    }

    void coverageCountsSumToTheLsfePointCount()
    {
        PlanParameters parameters;
        parameters.procedure = Procedure::Acceptance;
        parameters.lsfe.positions = 777;
        parameters.te_static.duration_s = 60.0;
        const PlanPreview preview = computePlanPreview(parameters, PlanInstrument{});
        QVERIFY2(preview.error.isEmpty(), qPrintable(preview.error));
        QCOMPARE(preview.coverage.columns, kCoverageCells);
        QCOMPARE(preview.coverage.total(), 777);
        // A uniform draw over 0.9 of the detector reaches every one of the 16 x 16 cells
        // only by chance; the centre cells must hold points.
        QVERIFY(preview.coverage.count(7, 7) > 0);

        parameters.lsfe.jittered_grid = true;
        const CoverageGrid grid = computePlanPreview(parameters, PlanInstrument{}).coverage;
        QCOMPARE(grid.total(), 777);
    }

    void thirdPixelRouteHasItsPhaseMassAtThirds()
    {
        PlanParameters parameters;
        parameters.procedure = Procedure::Hsfe;
        parameters.hsfe.step_pixel_fraction = 1.0 / 3.0;
        parameters.hsfe.steps_per_route = 30;
        const Plan plan = buildPlan(parameters, PlanInstrument{});
        constexpr int bins = 24;
        const PhaseHistogram route1 = subPixelPhases(plan, bins, PhaseSelection{1});
        QCOMPARE(route1.total(), 30);
        // Route 1 moves along x from a whole pixel: phases 0, 1/3, 2/3, ten each.
        QCOMPARE(route1.x_counts[0], 10);
        QCOMPARE(route1.x_counts[bins / 3], 10);
        QCOMPARE(route1.x_counts[2 * bins / 3], 10);
        // Across the route it sits at the phase 1/6.
        QCOMPARE(route1.y_counts[bins / 6], 30);

        // Route 5 (the second Y route) starts at phase 1/3 along y.
        const PhaseHistogram route5 = subPixelPhases(plan, bins, PhaseSelection{5});
        QCOMPARE(route5.y_counts[0] + route5.y_counts[bins / 3] + route5.y_counts[2 * bins / 3], 30);
        QCOMPARE(route5.x_counts[bins / 2], 30);

        // The default 1/3.5 px step spreads the phases over more bins.
        parameters.hsfe.step_pixel_fraction = 1.0 / 3.5;
        const PhaseHistogram spread = subPixelPhases(buildPlan(parameters, PlanInstrument{}), bins, PhaseSelection{1});
        QVERIFY(spread.x_counts[0] + spread.x_counts[bins / 3] + spread.x_counts[2 * bins / 3] < 30);
    }

    void phaseOfAPositionJustBelowAWholePixelIsZero()
    {
        QCOMPARE(pixelPhase(478.0 - 1e-12), 0.0);
        QCOMPARE(pixelPhase(12.25), 0.25);
        QCOMPARE(pixelPhase(-0.25), 0.75);
    }

    void dryRunSummarySaysRejectedWithTheReason()
    {
        PlanInstrument instrument;
        instrument.limits.rotation_max_deg = 2.0;
        PlanParameters parameters;
        parameters.te_single.positions = 100;
        const PlanPreview preview = computePlanPreview(parameters, instrument);
        QVERIFY(!preview.report.ok);
        const QString summary = dryRunSummary(preview);
        QVERIFY2(summary.startsWith(QStringLiteral("rejected")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("rotation")));
        instrument.limits.rotation_max_deg = 30.0;
        QVERIFY(dryRunSummary(computePlanPreview(parameters, instrument)).startsWith(QStringLiteral("passes")));
    }
};

QTEST_GUILESS_MAIN(PlannerModelTest)
#include "planner_model_test.moc"
