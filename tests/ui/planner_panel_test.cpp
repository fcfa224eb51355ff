// The planner panel on the simulated bench (virtual clock, built by the composition root):
// typing into its editors revalidates, the dry-run readout follows the parameters and
// the table's limits, and a large plan is built off the UI thread.
#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "ui/planner/coverage_map_widget.h"
#include "ui/planner/detector_map_widget.h"
#include "ui/planner/phase_histogram_plot.h"
#include "ui/planner/plan_previewer.h"
#include "ui/planner/planner_model.h"
#include "ui/planner/planner_panel.h"
#include "ui/plots/plot_export.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>
#include <qwt_plot_zoomer.h>

#include <set>
#include <utility>

using namespace starbench;
using namespace starbench::ui;

namespace {
PlanInstrument instrumentOfSimBench(const std::vector<std::string> &overrides = {})
{
    app::BenchChoice choice;
    choice.seed = 5;
    choice.overrides = overrides;
    hal::Bench bench = app::makeBench(choice);
    return planInstrumentOf(bench);
}

void retype(QWidget *editor, const QString &text)
{
    if (auto *spin = qobject_cast<QSpinBox *>(editor))
        spin->selectAll();
    else if (auto *line = qobject_cast<QLineEdit *>(editor))
        line->selectAll();
    QTest::keyClicks(editor, text);
}
} // namespace

class PlannerPanelTest : public QObject {
    Q_OBJECT

private slots:
    void spinBoxTypingUpdatesTheMarksAndTheReadout()
    {
        PlannerPanel panel(instrumentOfSimBench());
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCOMPARE(panel.procedure(), Procedure::TeSingle);
        auto *positions = panel.findChild<QSpinBox *>(QStringLiteral("plannerField:te_single.positions"));
        auto *reason = panel.findChild<QLabel *>(QStringLiteral("plannerError:te_single.positions"));
        auto *readout = panel.findChild<QLabel *>(QStringLiteral("plannerReadout"));
        QVERIFY(positions && reason && readout);
        QVERIFY2(readout->text().startsWith(QStringLiteral("passes")), qPrintable(readout->text()));
        QVERIFY(reason->isHidden());

        retype(positions, QStringLiteral("0"));
        QCOMPARE(positions->value(), 0);
        QVERIFY(reason->isVisible());
        QVERIFY(reason->text().contains(QStringLiteral("te_single.positions")));
        QVERIFY(!positions->styleSheet().isEmpty());
        QVERIFY(!panel.parameters());
        QVERIFY2(readout->text().startsWith(QStringLiteral("invalid parameters")), qPrintable(readout->text()));
        QVERIFY(panel.detectorMap().plan() == nullptr);

        retype(positions, QStringLiteral("120"));
        QVERIFY(reason->isHidden());
        QVERIFY(positions->styleSheet().isEmpty());
        QCOMPARE(panel.parameters()->te_single.positions, 120);
        QVERIFY2(readout->text().contains(QStringLiteral("120 steps")), qPrintable(readout->text()));
        QVERIFY(panel.detectorMap().plan() != nullptr);
        QCOMPARE(panel.detectorMap().plan()->steps.size(), std::size_t{120});
    }

    void readoutIsRejectedWhenTheTableLimitIsTooSmallAndRecovers()
    {
        // A rotation limit of 3 deg: te-single over 0.9 of a 20 deg field needs about 9 deg.
        PlannerPanel panel(instrumentOfSimBench({"turntable.limits.rotation_max_deg=3"}));
        QCOMPARE(panel.model().instrument().limits.rotation_max_deg, 3.0);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        auto *readout = panel.findChild<QLabel *>(QStringLiteral("plannerReadout"));
        QVERIFY2(readout->text().startsWith(QStringLiteral("rejected")), qPrintable(readout->text()));
        QVERIFY(readout->text().contains(QStringLiteral("beyond the limit 3 deg")));
        QVERIFY(panel.parameters());  // valid parameters, a plan the table cannot run

        // Positions over the central quarter need about 2.5 deg.
        auto *fraction = panel.findChild<QLineEdit *>(QStringLiteral("plannerField:te_single.field_fraction"));
        QVERIFY(fraction);
        retype(fraction, QStringLiteral("0.25"));
        QCOMPARE(panel.parameters()->te_single.field_fraction, 0.25);
        QVERIFY2(readout->text().startsWith(QStringLiteral("passes")), qPrintable(readout->text()));
    }

    void procedureChoiceDrawsTheRoutesAndThePhases()
    {
        PlannerPanel panel(instrumentOfSimBench());
        auto *procedure = panel.findChild<QComboBox *>(QStringLiteral("plannerProcedure"));
        procedure->setCurrentIndex(procedure->findText(QStringLiteral("hsfe")));
        QCOMPARE(panel.procedure(), Procedure::Hsfe);
        auto *step = panel.findChild<QLineEdit *>(QStringLiteral("plannerField:hsfe.step_pixel_fraction"));
        retype(step, QStringLiteral("1/3"));
        QCOMPARE(panel.parameters()->hsfe.step_pixel_fraction, 1.0 / 3.0);
        // 6 routes of 36 micro-steps and the 7 drift reference visits between them.
        QCOMPARE(panel.detectorMap().plan()->steps.size(), std::size_t{6 * 36 + 7});
        auto *route = panel.findChild<QComboBox *>(QStringLiteral("plannerPhaseRoute"));
        route->setCurrentIndex(1);  // route 1
        const PhaseHistogram &h = panel.phaseHistogram().histogram();
        QCOMPARE(h.total(), 36);
        QCOMPARE(h.x_counts[0] + h.x_counts[h.bins / 3] + h.x_counts[2 * h.bins / 3], 36);
        QCOMPARE(panel.coverageMap().coverage().total(), 0);  // no LSFE in an HSFE plan
    }

    // Acceptance has a check box per procedure it can include; ticked, the procedure's part
    // and its fields join the plan.
    void acceptanceIncludesAProcedureByItsCheckBox()
    {
        PlannerPanel panel(instrumentOfSimBench());
        auto *procedure = panel.findChild<QComboBox *>(QStringLiteral("plannerProcedure"));
        auto *include = panel.findChild<QCheckBox *>(QStringLiteral("plannerInclude:sensitivity"));
        QVERIFY(include);
        QVERIFY(!include->isEnabled());  // te-single is chosen
        procedure->setCurrentIndex(procedure->findText(QStringLiteral("acceptance")));
        QVERIFY(include->isEnabled());
        QVERIFY(panel.parameters()->acceptance_include.empty());
        QVERIFY(!panel.findChild<QWidget *>(QStringLiteral("plannerField:sensitivity.captures"))->parentWidget()->isEnabled());
        include->setChecked(true);
        QCOMPARE(panel.parameters()->acceptance_include, std::vector<Procedure>{Procedure::Sensitivity});
        QVERIFY(panel.findChild<QWidget *>(QStringLiteral("plannerField:sensitivity.captures"))->parentWidget()->isEnabled());
        procedure->setCurrentIndex(procedure->findText(QStringLiteral("te-single")));
        QVERIFY(!include->isEnabled());
        QVERIFY2(panel.parameters()->acceptance_include.empty(), "only acceptance includes");
    }

    // The rate list and the axes, edited as typed and ticked, redraw the sweeps; the plan is
    // the one `--param rate.rates_deg_s=0.5,2 --param rate.axes=tilt` asks for.
    void rateListAndAxesRedrawTheSweeps()
    {
        PlannerPanel panel(instrumentOfSimBench());
        auto *procedure = panel.findChild<QComboBox *>(QStringLiteral("plannerProcedure"));
        procedure->setCurrentIndex(procedure->findText(QStringLiteral("rate")));
        auto *rates = panel.findChild<QLineEdit *>(QStringLiteral("plannerField:rate.rates_deg_s"));
        auto *reason = panel.findChild<QLabel *>(QStringLiteral("plannerError:rate.rates_deg_s"));
        auto *azimuth = panel.findChild<QCheckBox *>(QStringLiteral("plannerChoice:rate.axes:azimuth"));
        auto *tilt = panel.findChild<QCheckBox *>(QStringLiteral("plannerChoice:rate.axes:tilt"));
        auto *both = panel.findChild<QCheckBox *>(QStringLiteral("plannerChoice:rate.axes:both"));
        auto *axes_reason = panel.findChild<QLabel *>(QStringLiteral("plannerError:rate.axes"));
        QVERIFY(rates && reason && azimuth && tilt && both && axes_reason);
        QVERIFY(azimuth->isChecked() && tilt->isChecked() && both->isChecked());
        const auto sweeps = [&panel] {
            std::set<double> shown_rates;
            std::set<RateAxis> shown_axes;
            if (const auto plan = panel.detectorMap().plan())
                for (const PlanStep &step : plan->steps)
                    if (step.hasRate()) {
                        shown_rates.insert(step.rate_deg_s);
                        shown_axes.insert(step.rate_axis);
                    }
            return std::pair{shown_rates, shown_axes};
        };
        QTRY_COMPARE(sweeps().first.size(), std::size_t{7});

        retype(rates, QStringLiteral("0.5, 2"));
        QTRY_COMPARE(sweeps().first, (std::set<double>{0.5, 2.0}));
        QCOMPARE(sweeps().second.size(), std::size_t{3});

        retype(rates, QStringLiteral("0.5, x, 2"));
        QVERIFY(!reason->isHidden());
        QCOMPARE(reason->text(), QStringLiteral("entry 2 of 3, \"x\", is not a number"));
        QVERIFY(!rates->styleSheet().isEmpty());
        QVERIFY(!panel.parameters());
        QTRY_VERIFY(panel.detectorMap().plan() == nullptr);
        QVERIFY2(panel.readoutText().contains(QStringLiteral("rate.rates_deg_s: entry 2 of 3")), qPrintable(panel.readoutText()));
        retype(rates, QStringLiteral("0.5, 2"));
        QVERIFY(reason->isHidden());

        azimuth->setChecked(false);
        both->setChecked(false);
        QTRY_COMPARE(sweeps().second, std::set<RateAxis>{RateAxis::Tilt});
        tilt->setChecked(false);
        QVERIFY(!axes_reason->isHidden());
        QCOMPARE(axes_reason->text(), QStringLiteral("choose at least one axis"));
        QVERIFY(!panel.parameters());
        tilt->setChecked(true);
        QVERIFY(axes_reason->isHidden());

        PlanParameters cli;
        cli.procedure = Procedure::Rate;
        app::applyPlanParameter(cli, QStringLiteral("rate.rates_deg_s=0.5,2"));
        app::applyPlanParameter(cli, QStringLiteral("rate.axes=tilt"));
        QCOMPARE(panel.parameters()->rate.rates_deg_s, cli.rate.rates_deg_s);
        QCOMPARE(panel.parameters()->rate.axes, cli.rate.axes);
        QTRY_COMPARE(sweeps().second, std::set<RateAxis>{RateAxis::Tilt});
        QCOMPARE(sweeps().first, (std::set<double>{0.5, 2.0}));

        // A plan loaded into the planner ticks its axes.
        PlanParameters loaded = cli;
        loaded.rate.axes = {RateAxis::Azimuth, RateAxis::Both};
        panel.setParameters(loaded);
        QVERIFY(azimuth->isChecked() && !tilt->isChecked() && both->isChecked());
        QCOMPARE(rates->text(), QStringLiteral("0.5, 2"));
    }

    // The histogram exports its bins (centre, count) and zooms like every plot.
    void phaseHistogramExportsItsBinsAndZooms()
    {
        PlannerPanel panel(instrumentOfSimBench());
        auto *procedure = panel.findChild<QComboBox *>(QStringLiteral("plannerProcedure"));
        procedure->setCurrentIndex(procedure->findText(QStringLiteral("hsfe")));
        panel.findChild<QComboBox *>(QStringLiteral("plannerPhaseRoute"))->setCurrentIndex(1);
        PhaseHistogramPlot &plot = panel.phaseHistogram();
        const PhaseHistogram &h = plot.histogram();
        QVERIFY(h.bins > 0);
        const QStringList rows = plotDataToCsv(plot).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 1 + 2 * h.bins);  // x and y, one row per bin
        int x_total = 0;
        for (const QString &row : rows)
            if (row.startsWith(QStringLiteral("x phase,")))
                x_total += row.section(QLatin1Char(','), 2, 2).toInt();
        QCOMPARE(x_total, h.total());
        QVERIFY(plot.canvas()->findChild<QwtPlotZoomer *>(QStringLiteral("plotZoomer")));
    }

    void largeLsfePlanIsBuiltOffTheUiThreadAndOnlyTheLatestShown()
    {
        PlannerPanel panel(instrumentOfSimBench());
        panel.model().setProcedure(Procedure::Lsfe);
        QVERIFY(panel.previewer().isPending());
        QVERIFY(panel.detectorMap().plan() == nullptr || panel.detectorMap().plan()->parameters.procedure != Procedure::Lsfe);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.previewer().isPending(), 20000);
        QCOMPARE(panel.coverageMap().coverage().total(), 5000);

        // A change while a build runs: that build's result is stale and dropped. The change
        // is made as the 4000-position build goes out, before its result can be handled here.
        const int dropped_before = panel.previewer().droppedResults();
        QSignalSpy builds(&panel.previewer(), &PlanPreviewer::buildStarted);
        QSignalSpy shown(&panel, &PlannerPanel::previewChanged);
        bool changed_during_the_build = false;
        connect(&panel.previewer(), &PlanPreviewer::buildStarted, this, [&] {
            if (builds.count() != 1)  // the spy sees the signal first
                return;
            changed_during_the_build = panel.previewer().isBuilding();
            panel.model().setText(QStringLiteral("lsfe.positions"), QStringLiteral("3000"));
        });
        panel.model().setText(QStringLiteral("lsfe.positions"), QStringLiteral("4000"));
        QVERIFY(!panel.previewer().isBuilding());  // debounced: nothing out yet
        QTRY_COMPARE_WITH_TIMEOUT(builds.count(), 1, 5000);
        QVERIFY(changed_during_the_build);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.previewer().isPending(), 20000);
        QCOMPARE(builds.count(), 2);  // the 4000 build, then the 3000 one
        QCOMPARE(panel.previewer().droppedResults(), dropped_before + 1);
        QCOMPARE(shown.count(), 1);   // only the latest was shown
        QCOMPARE(panel.coverageMap().coverage().total(), 3000);
        QCOMPARE(panel.previewer().preview()->plan->parameters.lsfe.positions, 3000);
        QVERIFY2(panel.readoutText().contains(QStringLiteral("3031 steps")),  // and 31 drift visits
                 qPrintable(panel.readoutText()));
    }

    void aResultForChangedParametersIsDropped()
    {
        PlanParameters large;
        large.procedure = Procedure::Lsfe;
        large.lsfe.positions = 20000;  // more than kSyncPositions: built off the UI thread
        PlanPreviewer previewer;
        QSignalSpy shown(&previewer, &PlanPreviewer::previewChanged);
        // The change comes while the first build runs: asked for from the build's start, on
        // this thread, before its result can be handled here (however fast the build is).
        PlanParameters changed = large;
        changed.lsfe.positions = 2000;
        bool changed_during_the_build = false;
        connect(&previewer, &PlanPreviewer::buildStarted, this, [&] {
            if (changed_during_the_build)
                return;
            changed_during_the_build = true;
            QVERIFY(previewer.isBuilding());
            previewer.request(changed, PlanInstrument{});
        });
        previewer.request(large, PlanInstrument{});
        QVERIFY(previewer.isPending());
        QVERIFY(!previewer.preview());
        QTRY_VERIFY_WITH_TIMEOUT(changed_during_the_build, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(!previewer.isPending(), 30000);
        QCOMPARE(previewer.droppedResults(), 1);
        QCOMPARE(shown.count(), 1);  // only the latest was shown
        QCOMPARE(previewer.preview()->plan->steps.size(), std::size_t{2000 + 21});  // and 21 drift visits

        // Invalid parameters in between: nothing is shown, then the next request is.
        previewer.clear();
        QVERIFY(!previewer.preview());
        large.lsfe.positions = 500;
        previewer.request(large, PlanInstrument{});
        QVERIFY(!previewer.isPending());  // small: built at once
        QCOMPARE(previewer.preview()->plan->steps.size(), std::size_t{500 + 6});  // and 6 drift visits
    }
};

QTEST_MAIN(PlannerPanelTest)
#include "planner_panel_test.moc"
