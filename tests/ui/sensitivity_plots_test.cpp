// The sensitivity plots draw the result's figures: detection probability with its Wilson
// interval, the chosen level and the limiting magnitude; NEA per axis beside its bound.
#include "ui/plots/plot_export.h"
#include "ui/plots/sensitivity_plots.h"

#include <QtTest>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>
#include <random>

using namespace starbench;
using namespace starbench::ui;

namespace {

template <typename Item> QList<Item *> itemsOf(const QwtPlot &plot, int rtti)
{
    QList<Item *> out;
    for (QwtPlotItem *item : plot.itemList(rtti))
        out.push_back(static_cast<Item *>(item));
    return out;
}

// A ladder 5 .. 9.5 mag at two positions, 20 captures each: every capture detected up to
// 7 mag, then two fewer per half magnitude; the centroid noise grows with magnitude.
SensitivityResult ladderResult(bool with_bound)
{
    std::mt19937 engine(7);
    std::vector<SensitivityStep> steps;
    for (int position = 0; position < 2; ++position)
        for (double m = 5.0; m <= 9.5 + 1e-9; m += 0.5) {
            SensitivityStep step{m, position, {}};
            const int detected = m <= 7.0 ? 20 : std::max(0, 20 - static_cast<int>(std::lround((m - 7.0) * 8.0)));
            std::normal_distribution<double> noise(0.0, 0.03 * std::pow(10.0, 0.2 * (m - 5.0)));
            for (int k = 0; k < 20; ++k) {
                SensitivityCapture c;
                c.detected = k < detected;
                c.x_px = c.detected ? 100.0 + position + noise(engine) : NAN;
                c.y_px = c.detected ? 200.0 + noise(engine) : NAN;
                c.energy_adu = c.detected ? 5000.0 * std::pow(10.0, -0.4 * (m - 5.0)) : 0.0;
                step.captures.push_back(c);
            }
            steps.push_back(step);
        }
    SensitivityOptions options;
    if (with_bound) {
        options.noise.psf_sigma_px = 0.8;
        options.noise.pixel_noise_e = 6.7;
    }
    return analyseSensitivity(steps, 20.0, options);
}

} // namespace

class SensitivityPlotsTest : public QObject {
    Q_OBJECT

private slots:
    void detectionPointsAreTheResultsProbabilitiesAndIntervals()
    {
        const SensitivityResult result = ladderResult(true);
        QVERIFY(result.limiting_magnitude.has_value());
        QwtPlot plot;
        buildSensitivityDetectionPlot(plot, result);
        const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 1);
        const auto bars = itemsOf<QwtPlotIntervalCurve>(plot, QwtPlotItem::Rtti_PlotIntervalCurve);
        QCOMPARE(bars.size(), 1);
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), static_cast<int>(result.magnitudes.size()));
        QCOMPARE(static_cast<int>(bars[0]->dataSize()), static_cast<int>(result.magnitudes.size()));
        for (int i = 0; i < static_cast<int>(result.magnitudes.size()); ++i) {
            const SensitivityAtMagnitude &m = result.magnitudes[static_cast<std::size_t>(i)];
            QCOMPARE(curves[0]->sample(i).x(), m.magnitude);
            QCOMPARE(curves[0]->sample(i).y(), m.detection_probability);
            QCOMPARE(bars[0]->sample(i).value, m.magnitude);
            QCOMPARE(bars[0]->sample(i).interval.minValue(), m.interval.lower);
            QCOMPARE(bars[0]->sample(i).interval.maxValue(), m.interval.upper);
        }
        QVERIFY(result.magnitudes.back().detection_probability < 0.5);  // the curve falls
        const auto markers = itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker);
        QCOMPARE(markers.size(), 2);
        QCOMPARE(markers[0]->lineStyle(), QwtPlotMarker::HLine);
        QCOMPARE(markers[0]->yValue(), result.detection_probability);
        QCOMPARE(markers[1]->lineStyle(), QwtPlotMarker::VLine);
        QCOMPARE(markers[1]->xValue(), *result.limiting_magnitude);
        QVERIFY(markers[1]->label().text().contains(QString::number(*result.limiting_magnitude, 'f', 2)));
    }

    void noLimitingMarkerWhenTheLadderNeverFalls()
    {
        SensitivityResult result = ladderResult(false);
        result.limiting_magnitude.reset();
        QwtPlot plot;
        buildSensitivityDetectionPlot(plot, result);
        QCOMPARE(itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker).size(), 1);
    }

    void neaCurvesAreTheResultsNeaAndBoundInEitherUnit()
    {
        const SensitivityResult result = ladderResult(true);
        for (const NeaUnit unit : {NeaUnit::Px, NeaUnit::Arcsec}) {
            QwtPlot plot;
            buildSensitivityNeaPlot(plot, result, unit);
            const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
            QCOMPARE(curves.size(), 4);  // NEA X, NEA Y, bound X, bound Y
            const double scale = unit == NeaUnit::Arcsec ? result.pixel_angle_arcsec : 1.0;
            int nea_points = 0, bound_points = 0;
            for (const SensitivityAtMagnitude &m : result.magnitudes) {
                if (std::isfinite(m.nea_x_px)) {
                    const double expected = unit == NeaUnit::Arcsec ? m.nea_x_arcsec : m.nea_x_px;
                    QCOMPARE(curves[0]->sample(nea_points).x(), m.magnitude);
                    QCOMPARE(curves[0]->sample(nea_points).y(), expected);
                    QCOMPARE(curves[1]->sample(nea_points).y(), unit == NeaUnit::Arcsec ? m.nea_y_arcsec : m.nea_y_px);
                    ++nea_points;
                }
                if (std::isfinite(m.bound_x_px)) {
                    QCOMPARE(curves[2]->sample(bound_points).x(), m.magnitude);
                    QCOMPARE(curves[2]->sample(bound_points).y(), scale * m.bound_x_px);
                    QCOMPARE(curves[3]->sample(bound_points).y(), scale * m.bound_y_px);
                    ++bound_points;
                }
            }
            QVERIFY(nea_points >= 5);
            QVERIFY(bound_points >= 5);
            QCOMPARE(static_cast<int>(curves[0]->dataSize()), nea_points);
            QCOMPARE(static_cast<int>(curves[2]->dataSize()), bound_points);
            QVERIFY(dynamic_cast<const QwtLogScaleEngine *>(plot.axisScaleEngine(QwtAxis::YLeft)) != nullptr);
            QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains(unit == NeaUnit::Arcsec ? "arcsec" : "px"));
        }
    }

    void withoutANoiseModelTheBoundIsEmpty()
    {
        QwtPlot plot;
        buildSensitivityNeaPlot(plot, ladderResult(false), NeaUnit::Px);
        const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 4);
        QVERIFY(curves[0]->dataSize() > 0);
        QCOMPARE(static_cast<int>(curves[2]->dataSize()), 0);
    }

    void anEmptyResultIsRefusedByName()
    {
        QwtPlot plot;
        try {
            buildSensitivityDetectionPlot(plot, SensitivityResult{});
            QFAIL("an empty result was drawn");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("no magnitudes"));
        }
    }

    void rendersOffscreen()
    {
        QwtPlot plot;
        buildSensitivityNeaPlot(plot, ladderResult(true));
        const QImage image = renderPlotToImage(plot, QSize(600, 400));
        QCOMPARE(image.size(), QSize(600, 400));
    }
};

QTEST_MAIN(SensitivityPlotsTest)
#include "sensitivity_plots_test.moc"
