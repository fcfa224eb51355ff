// The rate plots draw the result's figures: per axis, the mean error along the motion, the
// 3 sigma noise and the share tracked against rate, the threshold and the rate of loss.
#include "ui/plots/plot_export.h"
#include "ui/plots/rate_plots.h"

#include <QtTest>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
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

// Sweeps about azimuth (star along +x) and tilt (along +y) at 0.1 .. 5 deg/s, both
// directions, tags 6 ms late, 2 arcsec of noise growing with the rate; above 2 deg/s the
// tilt sweeps lose more and more of the star, and at 5 deg/s all of it (no noise there).
RateResult sweepsResult()
{
    std::mt19937_64 engine(11);
    std::vector<RateSweepData> sweeps;
    const double lag_s = 0.006;
    for (const char *axis : {"azimuth", "tilt"})
        for (double rate : {0.1, 0.5, 1.0, 2.0, 5.0})
            for (double direction : {1.0, -1.0}) {
                RateSweepData s;
                s.rate_deg_s = rate;
                s.axis = axis;
                const bool tilt = std::string(axis) == "tilt";
                s.direction_x = tilt ? 0.0 : direction;
                s.direction_y = tilt ? direction : 0.0;
                s.star_speed_arcsec_s = rate * 3600.0;
                std::normal_distribution<double> noise(0.0, 2.0 * (1.0 + rate));
                const double share = !tilt || rate < 2.0 ? 1.0 : (rate < 5.0 ? 0.6 : 0.0);
                const int n = 20, valid = static_cast<int>(std::lround(share * n));
                for (int k = 0; k < n; ++k) {
                    RateCapture c;
                    if (k < valid) {
                        c.valid = true;
                        c.along_deg = -1.0 + 2.0 * k / n;
                        c.error_x_arcsec = 1.5 - s.star_speed_arcsec_s * s.direction_x * lag_s + noise(engine);
                        c.error_y_arcsec = -0.5 - s.star_speed_arcsec_s * s.direction_y * lag_s + noise(engine);
                    }
                    s.captures.push_back(c);
                }
                sweeps.push_back(s);
            }
    return analyseRate(sweeps);
}

} // namespace

class RatePlotsTest : public QObject {
    Q_OBJECT

private slots:
    void curvesAreTheResultsFiguresPerAxis()
    {
        const RateResult result = sweepsResult();
        const std::vector<RateAxisCurves> curves = rateCurves(result);
        QCOMPARE(curves.size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(curves[0].axis), QStringLiteral("azimuth"));
        QCOMPARE(QString::fromStdString(curves[1].axis), QStringLiteral("tilt"));
        std::size_t shares = 0, noises = 0;
        for (const RateAtAxis &a : result.rates) {
            const RateAxisCurves &c = a.axis == "azimuth" ? curves[0] : curves[1];
            const auto at = [&](const RateSeries &s) {
                for (std::size_t i = 0; i < s.rate_deg_s.size(); ++i)
                    if (s.rate_deg_s[i] == a.rate_deg_s)
                        return s.value[i];
                return std::nan("");
            };
            QCOMPARE(at(c.valid_share), a.valid_share);
            ++shares;
            if (std::isfinite(a.noise_x_arcsec)) {
                QCOMPARE(at(c.noise_x_arcsec), a.noise_x_arcsec);
                QCOMPARE(at(c.noise_y_arcsec), a.noise_y_arcsec);
                QCOMPARE(at(c.mean_lag_arcsec), a.mean_lag_arcsec);
                ++noises;
            } else {
                QVERIFY(std::isnan(at(c.noise_x_arcsec)));  // left out, not drawn at zero
            }
        }
        QCOMPARE(shares, std::size_t(10));
        QCOMPARE(noises, std::size_t(9));  // tilt at 5 deg/s tracked nothing
        QCOMPARE(curves[1].noise_x_arcsec.rate_deg_s.size(), std::size_t(4));
    }

    void errorPlotDrawsTheMeanErrorAlongTheMotionAndNamesTheLag()
    {
        const RateResult result = sweepsResult();
        QVERIFY(std::abs(result.lag_ms - 6.0) < 0.5);
        QwtPlot plot;
        buildRateErrorPlot(plot, result);
        const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 2);
        QCOMPARE(curves[0]->title().text(), QStringLiteral("azimuth"));
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), 5);
        // The lag grows the error along the motion with the rate: 6 ms at 5 deg/s is 108".
        const QPointF fastest = curves[0]->sample(4);
        QCOMPARE(fastest.x(), 5.0);
        QVERIFY(std::abs(fastest.y() - 5.0 * 3600.0 * 0.006) < 5.0);
        QVERIFY(plot.title().text().contains(QString::number(result.lag_ms, 'f', 3)));
        QVERIFY(dynamic_cast<const QwtLogScaleEngine *>(plot.axisScaleEngine(QwtAxis::XBottom)) != nullptr);
    }

    void noisePlotHasXAndYPerAxis()
    {
        QwtPlot plot;
        buildRateNoisePlot(plot, sweepsResult());
        const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 4);
        QCOMPARE(curves[0]->title().text(), QStringLiteral("azimuth X"));
        QCOMPARE(curves[3]->title().text(), QStringLiteral("tilt Y"));
        QCOMPARE(static_cast<int>(curves[3]->dataSize()), 4);
        QVERIFY(curves[0]->sample(4).y() > curves[0]->sample(0).y());  // the noise grows with the rate
    }

    void trackingPlotMarksTheThresholdAndTheRateOfLoss()
    {
        const RateResult result = sweepsResult();
        QVERIFY(result.tracking_loss_deg_s.has_value());
        QVERIFY(*result.tracking_loss_deg_s > 2.0 && *result.tracking_loss_deg_s < 5.0);
        QwtPlot plot;
        buildRateTrackingPlot(plot, result);
        const auto markers = itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker);
        QCOMPARE(markers.size(), 2);
        QCOMPARE(markers[0]->yValue(), result.tracking_threshold);
        QCOMPARE(markers[1]->xValue(), *result.tracking_loss_deg_s);
        const auto curves = itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves[1]->sample(4).y(), 0.0);  // tilt at 5 deg/s: nothing tracked
    }

    void anEmptyResultIsRefusedByName()
    {
        QwtPlot plot;
        try {
            buildRateNoisePlot(plot, RateResult{});
            QFAIL("an empty result was drawn");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("no rates"));
        }
    }

    void rendersOffscreen()
    {
        QwtPlot plot;
        buildRateTrackingPlot(plot, sweepsResult());
        QCOMPARE(renderPlotToImage(plot, QSize(600, 400)).size(), QSize(600, 400));
    }
};

QTEST_MAIN(RatePlotsTest)
#include "rate_plots_test.moc"
