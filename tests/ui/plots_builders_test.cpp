// The plot builders fill a QwtPlot with what the result holds, and the export helpers
// render it offscreen to images and CSV.
#include "report_fixture.h"
#include "ui/plots/environment_plot.h"
#include "ui/plots/lsfe_plots.h"
#include "ui/plots/plot_export.h"
#include "ui/plots/series_plots.h"
#include "ui/plots/te_plots.h"
#include "ui/plots/trend_plot.h"

#include <QDateTime>
#include <QPainter>
#include <QSet>
#include <QSvgRenderer>
#include <QtTest>
#include <cmath>
#include <qwt_date.h>
#include <qwt_matrix_raster_data.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_spectrocurve.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_plot_vectorfield.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>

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

QList<QwtPlotCurve *> curvesOf(const QwtPlot &plot) { return itemsOf<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve); }

int distinctColours(const QImage &image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

// The plot's axis spans [lo, hi] (its scale was computed from the items, not left at
// Qwt's default 0..1000 or 0..100) without being much wider.
bool axisSpans(const QwtPlot &plot, QwtAxisId axis, double lo, double hi)
{
    const QwtScaleDiv &div = plot.axisScaleDiv(axis);
    const double width = hi - lo;
    return div.lowerBound() <= lo + 1e-9 * width && div.upperBound() >= hi - 1e-9 * width
           && div.upperBound() - div.lowerBound() < 2.0 * width;
}

// The fraction of the image's pixels that are strongly coloured (not white, grey, black).
double colouredFraction(const QImage &image)
{
    int coloured = 0, total = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2, ++total)
            coloured += QColor(image.pixel(x, y)).hsvSaturation() > 80 ? 1 : 0;
    return static_cast<double>(coloured) / total;
}

template <typename Call> QString invalidArgumentMessage(Call call)
{
    try {
        call();
    } catch (const std::invalid_argument &e) {
        return QString::fromUtf8(e.what());
    }
    return QString();
}

} // namespace

class PlotBuildersTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { campaign_ = fixture::campaign(); }

    void sigmaMapColoursEveryPositionBySigma()
    {
        QwtPlot plot;
        buildTeSigmaMapPlot(plot, campaign_.te_positions);
        buildTeSigmaMapPlot(plot, campaign_.te_positions);  // a rebuild replaces, not adds
        const auto maps = itemsOf<QwtPlotSpectroCurve>(plot, QwtPlotItem::Rtti_PlotSpectroCurve);
        QCOMPARE(maps.size(), 1);
        QCOMPARE(static_cast<int>(maps[0]->dataSize()), static_cast<int>(campaign_.te_positions.size()));
        for (int i = 0; i < static_cast<int>(campaign_.te_positions.size()); ++i) {
            const TePositionSummary &p = campaign_.te_positions[static_cast<std::size_t>(i)];
            const QwtPoint3D s = maps[0]->sample(i);
            QCOMPARE(s.x(), p.mean_x_px);
            QCOMPARE(s.y(), p.mean_y_px);
            QVERIFY(std::fabs(s.z() - std::sqrt(0.5 * (p.sigma_x_px * p.sigma_x_px + p.sigma_y_px * p.sigma_y_px))) < 1e-15);
        }
        QVERIFY(plot.axisWidget(QwtAxis::YRight)->isColorBarEnabled());
        QVERIFY(axisSpans(plot, QwtAxis::XBottom, 100.0, 1720.0));  // the fixture's positions, +- the noise
        QVERIFY(plot.axisScaleEngine(QwtAxis::YLeft)->testAttribute(QwtScaleEngine::Inverted));

        buildTeSigmaMapPlot(plot, campaign_.te_positions, TeSigmaComponent::Y);
        QCOMPARE(itemsOf<QwtPlotSpectroCurve>(plot, QwtPlotItem::Rtti_PlotSpectroCurve)[0]->sample(3).z(),
                 campaign_.te_positions[3].sigma_y_px);
        QVERIFY(invalidArgumentMessage([&] { buildTeSigmaMapPlot(plot, {}); }).contains("no positions"));
    }

    void sigmaPerPositionHasBothAxes()
    {
        QwtPlot plot;
        buildTeSigmaPerPositionPlot(plot, campaign_.te_positions);
        const auto curves = curvesOf(plot);
        QCOMPARE(curves.size(), 2);
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), static_cast<int>(campaign_.te_positions.size()));
        QCOMPARE(curves[1]->sample(5).y(), campaign_.te_positions[5].sigma_y_px);
        QVERIFY(plot.legend() != nullptr);
    }

    void deviationScatterPoolsDeviationsFromEachMean()
    {
        auto positions = fixture::teCentroids(4, 10, 3);
        positions.push_back({});  // a position that lost every capture is left out
        QwtPlot plot;
        buildTeDeviationScatterPlot(plot, positions);
        const auto curves = curvesOf(plot);
        QCOMPARE(curves.size(), 1);
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), 40);
        double mean_x = 0.0;
        for (int i = 10; i < 20; ++i)
            mean_x += positions[1][static_cast<std::size_t>(i - 10)].x_px / 10.0;
        QVERIFY(std::fabs(curves[0]->sample(12).x() - (positions[1][2].x_px - mean_x)) < 1e-12);
        QVERIFY(invalidArgumentMessage([&] {
                    std::vector<std::vector<CentroidSample>> empty(2);
                    buildTeDeviationScatterPlot(plot, empty);
                }).contains("no position has a centroid"));
    }

    void attitudeResidualsPerAxisAgainstTime()
    {
        QwtPlot plot;
        buildAttitudeResidualPlot(plot, *campaign_.te_static);
        QCOMPARE(curvesOf(plot).size(), 3);
        const StaticAxisTemporalError *axes[3] = {&campaign_.te_static->x, &campaign_.te_static->y, &campaign_.te_static->z};
        const QString names[3] = {QStringLiteral("X"), QStringLiteral("Y"), QStringLiteral("Z")};
        QList<QwtPlotCurve *> curves;
        for (int a = 0; a < 3; ++a) {
            for (QwtPlotCurve *c : curvesOf(plot))
                if (c->title().text() == names[a])
                    curves.push_back(c);
            QCOMPARE(curves.size(), a + 1);
            QCOMPARE(static_cast<int>(curves[a]->dataSize()), campaign_.te_static->sample_count);
            QCOMPARE(curves[a]->sample(7).y(), axes[a]->residual_arcsec[7]);
        }
        QVERIFY(curvesOf(plot).indexOf(curves[2]) < curvesOf(plot).indexOf(curves[0]));  // X drawn over the noisier Z
        QCOMPARE(curves[0]->sample(0).x(), 0.0);
        QVERIFY(axisSpans(plot, QwtAxis::XBottom, 0.0, (campaign_.te_static->sample_count - 1) * 0.2));
        QVERIFY(std::fabs(curves[0]->sample(10).x() - 2.0) < 1e-9);  // 5 Hz
        QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains("arcsec"));
        QVERIFY(invalidArgumentMessage([&] { buildAttitudeResidualPlot(plot, StaticTemporalError{}); }).contains("no samples"));
    }

    void hsfeRoutesResidualEnergyAndSCurve()
    {
        const HsfeResult &hsfe = *campaign_.hsfe;
        QwtPlot plot;
        buildHsfeResidualPlot(plot, hsfe);
        auto curves = curvesOf(plot);
        QCOMPARE(curves.size(), 6);
        for (int r = 0; r < 6; ++r)
            QCOMPARE(static_cast<int>(curves[r]->dataSize()), 36);
        QCOMPARE(curves[4]->sample(9).y(), hsfe.routes[4].residual_px[9]);
        QCOMPARE(curves[4]->sample(9).x(), hsfe.routes[4].position_px[9]);

        buildHsfeEnergyPlot(plot, hsfe);
        curves = curvesOf(plot);
        QCOMPARE(curves.size(), 6);
        QCOMPARE(curves[2]->sample(3).y(), hsfe.routes[2].energy_adu[3]);

        buildHsfeSCurvePlot(plot, *hsfe.x);
        curves = curvesOf(plot);
        QCOMPARE(curves.size(), 2);
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), static_cast<int>(hsfe.x->folded_phase.size()));
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), 3 * 36);
        QCOMPARE(curves[0]->style(), QwtPlotCurve::NoCurve);
        QCOMPARE(static_cast<int>(curves[1]->dataSize()), 101);
        QCOMPARE(curves[1]->sample(50).y(), hsfe.x->s_curve.curve_px[50]);

        QVERIFY(invalidArgumentMessage([&] { buildHsfeResidualPlot(plot, HsfeResult{}); }).contains("no routes"));
        QVERIFY(invalidArgumentMessage([&] { buildHsfeSCurvePlot(plot, HsfeAxisResult{}); }).contains("no folded points"));
    }

    void lsfePositionAnglesAreTheGridsTableAngles()
    {
        const auto grid = synthetic::makeGrid(60, 3, synthetic::nominalPinhole(), {0.1, 0.03}, 0.02, 5);
        const LsfeResult lsfe = analyseLsfe(grid.positions, LsfeInstrument{synthetic::kNominalCamera, synthetic::kScale});
        QVERIFY(lsfe.camera_estimated);  // a mounting rotation to undo
        const LsfePositionAngles angles = lsfePositionAngles(lsfe);
        QCOMPARE(static_cast<int>(angles.rotation_deg.size()), 60);
        for (std::size_t i = 0; i < 60; ++i) {
            QVERIFY(std::fabs(angles.rotation_deg[i] - grid.positions[i].table.rotation.inDegrees()) < 1e-9);
            QVERIFY(std::fabs(angles.tilt_deg[i] - grid.positions[i].table.tilt.inDegrees()) < 1e-9);
        }
    }

    void lsfeSurfaceSpectrogramSpansTheFittedSurface()
    {
        const LsfeResult &lsfe = *campaign_.lsfe;
        QwtPlot plot;
        buildLsfeSurfacePlot(plot, lsfe, LsfeComponentId::X);
        const auto spectrograms = itemsOf<QwtPlotSpectrogram>(plot, QwtPlotItem::Rtti_PlotSpectrogram);
        QCOMPARE(spectrograms.size(), 1);
        const auto *data = dynamic_cast<const QwtMatrixRasterData *>(spectrograms[0]->data());
        QVERIFY(data != nullptr);
        QCOMPARE(data->numColumns(), kLsfeSurfaceColumns);
        QCOMPARE(data->numRows(), kLsfeSurfaceRows);
        const LsfeSurfaceRaster raster = sampleLsfeSurface(lsfe, LsfeComponentId::X, kLsfeSurfaceColumns, kLsfeSurfaceRows);
        QCOMPARE(data->interval(Qt::ZAxis).minValue(), raster.min_arcsec);
        QCOMPARE(data->interval(Qt::ZAxis).maxValue(), raster.max_arcsec);
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).lowerBound(), raster.rotation_min_deg);
        QCOMPARE(plot.axisScaleDiv(QwtAxis::YLeft).upperBound(), raster.tilt_max_deg);
        QVERIFY(raster.rotation_min_deg < -8.5 && raster.rotation_max_deg > 8.5);  // the grid's +-9 deg
        // The surface at every position's angles is the fitted value there.
        const LsfePositionAngles angles = lsfePositionAngles(lsfe);
        double worst_arcsec = 0.0;
        for (std::size_t i = 0; i < angles.rotation_deg.size(); ++i)
            worst_arcsec = std::max(worst_arcsec, std::fabs(data->value(angles.rotation_deg[i], angles.tilt_deg[i])
                                                            - lsfe.x.fitted_arcsec[i]));
        QVERIFY2(worst_arcsec < 0.02, qPrintable(QString::number(worst_arcsec)));
        // The fitted values lie within the raster's range (up to the corners' extrapolation).
        const auto [lo, hi] = std::minmax_element(lsfe.x.fitted_arcsec.begin(), lsfe.x.fitted_arcsec.end());
        QVERIFY(raster.min_arcsec < *lo + 0.05 && raster.max_arcsec > *hi - 0.05);
        QVERIFY(raster.max_arcsec - raster.min_arcsec > 1.0);  // arcsecond-level distortion
        QVERIFY(plot.axisTitle(QwtAxis::XBottom).text().contains("deg"));
        QVERIFY(invalidArgumentMessage([&] { sampleLsfeSurface(lsfe, LsfeComponentId::X, 1, 5); }).contains("2 x 2"));
        QVERIFY(invalidArgumentMessage([&] { buildLsfeSurfacePlot(plot, LsfeResult{}); }).contains("no positions"));
    }

    void lsfeResidualMapAndVectorFieldHaveOneEntryPerPosition()
    {
        const LsfeResult &lsfe = *campaign_.lsfe;
        QwtPlot plot;
        buildLsfeResidualMapPlot(plot, lsfe, LsfeComponentId::Total);
        const auto maps = itemsOf<QwtPlotSpectroCurve>(plot, QwtPlotItem::Rtti_PlotSpectroCurve);
        QCOMPARE(maps.size(), 1);
        QCOMPARE(static_cast<int>(maps[0]->dataSize()), lsfe.position_count);
        QCOMPARE(maps[0]->sample(17).z(), lsfe.total.residual_arcsec[17]);
        QCOMPARE(maps[0]->colorRange().minValue(), -maps[0]->colorRange().maxValue());

        buildLsfeErrorVectorPlot(plot, lsfe);
        const auto fields = itemsOf<QwtPlotVectorField>(plot, QwtPlotItem::Rtti_PlotVectorField);
        QCOMPARE(fields.size(), 1);
        QCOMPARE(static_cast<int>(fields[0]->dataSize()), lsfe.position_count);
        const LsfePositionAngles angles = lsfePositionAngles(lsfe);
        QVERIFY(axisSpans(plot, QwtAxis::YLeft, *std::min_element(angles.tilt_deg.begin(), angles.tilt_deg.end()),
                          *std::max_element(angles.tilt_deg.begin(), angles.tilt_deg.end())));
        const QwtVectorFieldSample s = fields[0]->sample(11);
        QCOMPARE(s.vx, lsfe.x.theta_arcsec[11]);
        QCOMPARE(s.vy, lsfe.y.theta_arcsec[11]);
        double longest = 0.0;
        for (int i = 0; i < lsfe.position_count; ++i)
            longest = std::max(longest, std::hypot(lsfe.x.theta_arcsec[static_cast<std::size_t>(i)],
                                                   lsfe.y.theta_arcsec[static_cast<std::size_t>(i)]));
        QVERIFY(std::fabs(fields[0]->magnitudeScaleFactor() * longest - kLsfeLongestArrowPx) < 1e-9);
        QVERIFY(plot.title().text().contains(QString::number(longest, 'f', 2)));
    }

    void environmentTrendsWithLimitMarkers()
    {
        const auto input = fixture::reportInput(fixture::campaign({4, 5, 20, 36, 40, 3}));
        QwtPlot plot;
        buildEnvironmentPlot(plot, input.environment, LabLimits{});
        const auto curves = curvesOf(plot);
        QCOMPARE(curves.size(), 3);
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), 60);
        QCOMPARE(curves[0]->sample(30).y(), 23.5);
        QCOMPARE(curves[2]->yAxis(), QwtAxisId(QwtAxis::YRight));
        QCOMPARE(curves[2]->sample(10).y(), input.environment[10].relative_humidity_pct);
        const auto markers = itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker);
        QCOMPARE(markers.size(), 4);
        QList<double> values;
        for (const QwtPlotMarker *m : markers)
            values.push_back(m->yValue());
        QCOMPARE(values, (QList<double>{17.0, 23.0, 40.0, 80.0}));
        QCOMPARE(markers[3]->yAxis(), QwtAxisId(QwtAxis::YRight));
        // The limits are inside the visible range even where the readings never reach them.
        QVERIFY(plot.axisScaleDiv(QwtAxis::YLeft).lowerBound() < 17.0);
        QVERIFY(plot.axisScaleDiv(QwtAxis::YRight).upperBound() > 80.0);

        buildEnvironmentPlot(plot, input.environment);
        QCOMPARE(itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker).size(), 0);
        QVERIFY(invalidArgumentMessage([&] { buildEnvironmentPlot(plot, {}); }).contains("no readings"));
    }

    // The control chart of a figure across archived sessions: the points, intervals and limits
    // as core's trend has them; a point outside mean +- 3 sigma marked; by serial or by date.
    void trendControlChartMarksThePointOutOfControl()
    {
        archive::Trend trend;
        trend.quantity = "lsfe.x";
        for (int i = 0; i < 20; ++i) {
            archive::TrendPoint p;
            p.session_uuid = "u" + std::to_string(i);
            p.serial = "SN-" + std::to_string(100 + i);
            p.created_utc = "2026-03-" + std::string(i < 9 ? "0" : "") + std::to_string(i + 1) + "T08:00:00Z";
            p.value_arcsec = 1.0 + 0.01 * (i % 5);
            if (i % 2 == 0) {
                p.lower_arcsec = p.value_arcsec - 0.1;
                p.upper_arcsec = p.value_arcsec + 0.2;
            }
            p.limit_arcsec = i < 10 ? 3.0 : 2.5;
            trend.points.push_back(p);
        }
        trend.points[13].value_arcsec = 4.0; // far outside the others' spread
        archive::computeControlLimits(trend);
        QVERIFY(trend.points[13].out_of_control);

        const TrendChartData by_serial = trendChartData(trend, TrendAxis::UnitSerial);
        QCOMPARE(by_serial.x.size(), 20);
        QCOMPARE(by_serial.x[13], 13.0);
        QCOMPARE(by_serial.labels[13], QStringLiteral("SN-113"));
        QCOMPARE(by_serial.out_of_control, QVector<int>{13});
        QCOMPARE(by_serial.with_interval.size(), 10);
        QCOMPARE(by_serial.upper_arcsec[1], trend.points[2].upper_arcsec.value());
        QCOMPARE(by_serial.limit_arcsec[12], 2.5);
        QCOMPARE(by_serial.mean_arcsec, trend.mean_arcsec);
        QCOMPARE(by_serial.upper_control_arcsec, trend.mean_arcsec + 3.0 * trend.sigma_arcsec);

        QwtPlot plot;
        buildTrendPlot(plot, by_serial);
        const auto curves = curvesOf(plot);
        QCOMPARE(curves.size(), 3); // value, limit, out of control
        QCOMPARE(curves[0]->title().text(), QStringLiteral("value"));
        QCOMPARE(static_cast<int>(curves[0]->dataSize()), 20);
        QCOMPARE(curves[0]->sample(13).y(), 4.0);
        QCOMPARE(curves[1]->title().text(), QStringLiteral("limit"));
        QCOMPARE(curves[1]->sample(15).y(), 2.5);
        QCOMPARE(curves[2]->title().text(), QStringLiteral("out of control"));
        QCOMPARE(static_cast<int>(curves[2]->dataSize()), 1);
        QCOMPARE(curves[2]->sample(0), QPointF(13.0, 4.0));
        const auto intervals = itemsOf<QwtPlotIntervalCurve>(plot, QwtPlotItem::Rtti_PlotIntervalCurve);
        QCOMPARE(intervals.size(), 1);
        QCOMPARE(static_cast<int>(intervals[0]->dataSize()), 10);
        QList<double> levels;
        for (const QwtPlotMarker *m : itemsOf<QwtPlotMarker>(plot, QwtPlotItem::Rtti_PlotMarker))
            levels.push_back(m->yValue());
        QCOMPARE(levels, (QList<double>{trend.mean_arcsec, trend.upper_control_arcsec, trend.lower_control_arcsec}));
        QCOMPARE(plot.axisScaleDraw(QwtAxis::XBottom)->label(13.0).text(), QStringLiteral("SN-113"));
        QVERIFY(plot.axisScaleDiv(QwtAxis::YLeft).upperBound() > 4.0);

        const TrendChartData by_date = trendChartData(trend, TrendAxis::Date);
        QCOMPARE(by_date.x[0], QwtDate::toDouble(QDateTime(QDate(2026, 3, 1), QTime(8, 0), Qt::UTC)));
        QCOMPARE(by_date.x[13] - by_date.x[12], 86'400'000.0);
        buildTrendPlot(plot, by_date);
        QCOMPARE(static_cast<int>(curvesOf(plot)[0]->dataSize()), 20);

        trend.points[4].created_utc = "yesterday";
        QVERIFY(invalidArgumentMessage([&] { trendChartData(trend, TrendAxis::Date); }).contains("\"yesterday\""));
        QVERIFY(invalidArgumentMessage([&] { trendChartData(archive::Trend{}, TrendAxis::UnitSerial); })
                    .contains("no archived session"));
    }

    void rendersToPngOfTheRequestedSize()
    {
        QwtPlot plot;
        buildLsfeSurfacePlot(plot, *campaign_.lsfe);
        const QByteArray png = renderPlotToPng(plot, QSize(640, 360));
        QVERIFY(png.startsWith("\x89PNG"));
        QImage image;
        QVERIFY(image.loadFromData(png, "PNG"));
        QCOMPARE(image.size(), QSize(640, 360));
        QVERIFY(distinctColours(image) > 20);  // a coloured surface, axes and text
        QVERIFY2(colouredFraction(image) > 0.5, qPrintable(QString::number(colouredFraction(image))));  // it fills the canvas

        buildAttitudeResidualPlot(plot, *campaign_.te_static);
        const QImage lines = renderPlotToImage(plot, QSize(300, 200));
        QCOMPARE(lines.size(), QSize(300, 200));
        QVERIFY(distinctColours(lines) > 3);
        QVERIFY(invalidArgumentMessage([&] { renderPlotToPng(plot, QSize(0, 10)); }).contains("size"));
    }

    void rendersToSvgOfTheRequestedSize()
    {
        QwtPlot plot;
        buildHsfeSCurvePlot(plot, *campaign_.hsfe->y);
        const QByteArray svg = renderPlotToSvg(plot, QSize(500, 300));
        QVERIFY(svg.contains("<svg"));
        QVERIFY(svg.contains("HSFE S-curve, Y axis"));
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QCOMPARE(renderer.defaultSize(), QSize(500, 300));
        QImage back(500, 300, QImage::Format_RGB32);
        back.fill(Qt::white);
        QPainter painter(&back);
        renderer.render(&painter);
        painter.end();
        QVERIFY(distinctColours(back) > 3);
    }

    void exportsTheSeriesAsCsv()
    {
        QwtPlot plot;
        buildHsfeSCurvePlot(plot, *campaign_.hsfe->x);
        const QStringList lines = plotDataToCsv(plot).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.front(), QStringLiteral("series,x,y,z,vx,vy"));
        QCOMPARE(lines.size(), 1 + 108 + 101);
        const QStringList first = lines[1].split(QLatin1Char(','));
        QCOMPARE(first[0], QStringLiteral("folded residuals"));
        QVERIFY(std::fabs(first[1].toDouble() - campaign_.hsfe->x->folded_phase[0]) < 1e-11);
        QVERIFY(std::fabs(first[2].toDouble() - campaign_.hsfe->x->folded_residual_px[0]) < 1e-11);

        buildLsfeErrorVectorPlot(plot, *campaign_.lsfe);
        const QStringList vectors = plotDataToCsv(plot).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(vectors.size(), 1 + campaign_.lsfe->position_count);
        const QStringList v = vectors[1].split(QLatin1Char(','));
        QCOMPARE(v.size(), 6);
        QVERIFY(v[3].isEmpty());
        QVERIFY(std::fabs(v[4].toDouble() - campaign_.lsfe->x.theta_arcsec[0]) < 1e-9);

        buildLsfeSurfacePlot(plot, *campaign_.lsfe);
        QCOMPARE(plotDataToCsv(plot).count(QLatin1Char('\n')), 1 + kLsfeSurfaceColumns * kLsfeSurfaceRows);

        QwtPlot named;
        auto *curve = new QwtPlotCurve(QStringLiteral("lab \"A\", bench 2"));  // quoted, quotes doubled
        curve->setSamples(QVector<double>{1.0, 2.0}, QVector<double>{3.0, 4.5});
        curve->attach(&named);
        QCOMPARE(plotDataToCsv(named), QStringLiteral("series,x,y,z,vx,vy\n\"lab \"\"A\"\", bench 2\",1,3,,,\n"
                                                      "\"lab \"\"A\"\", bench 2\",2,4.5,,,\n"));
    }

private:
    CampaignResult campaign_;
};

QTEST_MAIN(PlotBuildersTest)
#include "plots_builders_test.moc"
