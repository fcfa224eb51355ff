// The thermal procedure's drawings: the planner's profile (setpoint against bench time,
// settling then measuring per plateau) and the result's bias against temperature with
// both fits and the legs apart.
#include "core/plan/plan.h"
#include "ui/planner/thermal_profile.h"
#include "ui/planner/thermal_profile_plot.h"
#include "ui/plots/thermal_plots.h"

#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

using namespace starbench;

namespace {

std::vector<QwtPlotCurve *> curvesOf(QwtPlot &plot)
{
    std::vector<QwtPlotCurve *> curves;
    for (QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        curves.push_back(static_cast<QwtPlotCurve *>(item));
    return curves;
}

ThermalResult profileResult()
{
    ThermalResult r;
    r.reference_temperature_c = 22.0;
    r.positions = 3;
    r.x.coefficient_arcsec_per_c = 1.8;
    r.x.hysteresis_arcsec = 5.0;
    r.x.quadratic_slope_arcsec_per_c = 1.8;
    r.x.quadratic_arcsec_per_c2 = 0.001;
    r.y = r.x;
    const double temperatures[] = {22.0, 32.0, 42.0, 32.0, 22.0};
    for (int i = 0; i < 5; ++i) {
        const bool down = i > 2;
        const double bias = 1.8 * (temperatures[i] - 22.0) + (down ? 5.0 : 0.0);
        r.plateaus.push_back({i, temperatures[i] - 2.0, temperatures[i], down, bias, -bias});
    }
    return r;
}

} // namespace

class ThermalPlotsTest : public QObject {
    Q_OBJECT
private slots:
    void theProfileSettlesThenMeasuresEachPlateauInOrder()
    {
        PlanParameters p;
        p.procedure = Procedure::Thermal;
        PlanInstrument instrument;
        instrument.thermal_time_constant_s = 900.0;
        const Plan plan = buildPlan(p, instrument);
        const std::vector<ui::ThermalPlateauSpan> spans = ui::thermalProfileSpans(plan);
        QCOMPARE(spans.size(), std::size_t(5));
        QCOMPARE(spans[2].setpoint_c, 40.0);
        QCOMPARE(spans[0].settled_s - spans[0].start_s, 300.0);  // the first plateau only holds
        for (std::size_t i = 0; i < spans.size(); ++i) {
            QVERIFY(spans[i].settled_s >= spans[i].start_s);
            // Three positions of ten 100 ms captures, each after the 0.3 s settle.
            QVERIFY(qAbs(spans[i].end_s - spans[i].settled_s - 3 * (0.3 + 1.0)) < 1e-9);
            if (i > 0)
                QCOMPARE(spans[i].start_s, spans[i - 1].end_s);
        }
        QVERIFY(qAbs(spans[1].settled_s - spans[1].start_s - thermalSettleEstimateS(10.0, p.thermal, instrument)) < 1e-9);

        ui::ThermalProfilePlot plot;
        plot.showProfile(spans);
        const std::vector<QwtPlotCurve *> curves = curvesOf(plot);
        QCOMPARE(curves.size(), std::size_t(2));
        QCOMPARE(curves[0]->dataSize(), std::size_t(3 * 5));  // a segment and a break per plateau
        QCOMPARE(curves[0]->sample(3).y(), 30.0);

        PlanParameters te;
        te.te_single.positions = 2;
        QVERIFY(ui::thermalProfileSpans(buildPlan(te, PlanInstrument{})).empty());
    }

    void theBiasPlotShowsBothLegsAndBothFits()
    {
        QwtPlot plot;
        ui::buildThermalBiasPlot(plot, profileResult(), ui::ThermalAxisChoice::X);
        const std::vector<QwtPlotCurve *> curves = curvesOf(plot);
        QStringList titles;
        for (QwtPlotCurve *c : curves)
            titles << c->title().text();
        QVERIFY2(titles.size() == 5, qPrintable(titles.join(QStringLiteral(" | "))));
        QCOMPARE(titles[0], QStringLiteral("up leg"));
        QCOMPARE(titles[1], QStringLiteral("down leg"));
        QVERIFY(titles[2].startsWith(QStringLiteral("linear fit, 1.8000")));
        QVERIFY(titles[3].startsWith(QStringLiteral("linear fit, down leg")));
        QCOMPARE(titles[4], QStringLiteral("quadratic fit"));
        QCOMPARE(curves[0]->dataSize(), std::size_t(3));
        QCOMPARE(curves[1]->dataSize(), std::size_t(2));
        // The fit lines pass through the points they were fitted to (no noise here).
        const QwtPlotCurve *up_fit = curves[2];
        QVERIFY(qAbs(up_fit->sample(0).y() - 0.0) < 1e-9);
        QVERIFY(qAbs(up_fit->sample(static_cast<int>(up_fit->dataSize()) - 1).y() - 36.0) < 1e-9);
        QVERIFY(qAbs(curves[3]->sample(0).y() - 5.0) < 1e-9);

        ThermalResult empty;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ui::buildThermalBiasPlot(plot, empty, ui::ThermalAxisChoice::Y));
    }
};

QTEST_MAIN(ThermalPlotsTest)
#include "thermal_plots_test.moc"
