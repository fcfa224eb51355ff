#include "ui/plots/lsfe_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <algorithm>
#include <cmath>
#include <qwt_matrix_raster_data.h>
#include <qwt_plot.h>
#include <qwt_plot_spectrocurve.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_plot_vectorfield.h>
#include <qwt_point_3d.h>
#include <qwt_vectorfield_symbol.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

const QString kRotationTitle = QStringLiteral("table rotation (deg)");
const QString kTiltTitle = QStringLiteral("table tilt (deg)");

void requirePositions(const LsfeResult &lsfe, const char *what)
{
    if (lsfe.predicted_vectors.empty())
        throw std::invalid_argument(std::string(what) + ": the LSFE result has no positions");
}

} // namespace

void buildLsfeSurfacePlot(QwtPlot &plot, const LsfeResult &lsfe, LsfeComponentId component)
{
    requirePositions(lsfe, "LSFE surface plot");
    const LsfeSurfaceRaster raster = sampleLsfeSurface(lsfe, component, kLsfeSurfaceColumns, kLsfeSurfaceRows);
    resetPlot(plot, QStringLiteral("LSFE error surface (%1), order %2").arg(lsfeComponentName(component)).arg(lsfe.surface_order),
              kRotationTitle, kTiltTitle);
    const QwtInterval range = valueRange(raster.values_arcsec.data(), static_cast<int>(raster.values_arcsec.size()));
    auto *data = new QwtMatrixRasterData;
    // Qwt puts the matrix values at cell centres: the cells reach half a step beyond the
    // outer nodes, so that the nodes sit on the region's edges.
    const double half_rotation = 0.5 * raster.rotationStepDeg(), half_tilt = 0.5 * raster.tiltStepDeg();
    data->setInterval(Qt::XAxis, QwtInterval(raster.rotation_min_deg - half_rotation, raster.rotation_max_deg + half_rotation));
    data->setInterval(Qt::YAxis, QwtInterval(raster.tilt_min_deg - half_tilt, raster.tilt_max_deg + half_tilt));
    data->setInterval(Qt::ZAxis, range);
    data->setValueMatrix(QVector<double>(raster.values_arcsec.begin(), raster.values_arcsec.end()), raster.columns);
    data->setResampleMode(QwtMatrixRasterData::BilinearInterpolation);
    auto *spectrogram = new QwtPlotSpectrogram(QStringLiteral("fitted surface"));
    spectrogram->setColorMap(makeValueColorMap());
    spectrogram->setData(data);
    spectrogram->attach(&plot);
    plot.setAxisScale(QwtAxis::XBottom, raster.rotation_min_deg, raster.rotation_max_deg);
    plot.setAxisScale(QwtAxis::YLeft, raster.tilt_min_deg, raster.tilt_max_deg);
    showColorBar(plot, range, QStringLiteral("fitted error (arcsec)"));
    finishPlot(plot);
}

void buildLsfeResidualMapPlot(QwtPlot &plot, const LsfeResult &lsfe, LsfeComponentId component)
{
    requirePositions(lsfe, "LSFE residual map");
    const LsfeComponent &values = lsfeComponent(lsfe, component);
    const LsfePositionAngles angles = lsfePositionAngles(lsfe);
    if (values.residual_arcsec.size() != angles.rotation_deg.size())
        throw std::invalid_argument("LSFE residual map: " + std::to_string(values.residual_arcsec.size())
                                    + " residuals for " + std::to_string(angles.rotation_deg.size()) + " positions");
    resetPlot(plot, QStringLiteral("LSFE residual after the surface fit (%1)").arg(lsfeComponentName(component)),
              kRotationTitle, kTiltTitle);
    QVector<QwtPoint3D> points;
    points.reserve(static_cast<qsizetype>(angles.rotation_deg.size()));
    for (std::size_t i = 0; i < angles.rotation_deg.size(); ++i)
        points.push_back(QwtPoint3D(angles.rotation_deg[i], angles.tilt_deg[i], values.residual_arcsec[i]));
    // Symmetric about zero, so the colour of zero is the middle of the bar.
    double largest = 0.0;
    for (double r : values.residual_arcsec)
        largest = std::max(largest, std::fabs(r));
    const QwtInterval range = largest > 0.0 ? QwtInterval(-largest, largest) : QwtInterval(-1.0, 1.0);
    auto *map = new QwtPlotSpectroCurve(QStringLiteral("residual"));
    map->setColorMap(makeValueColorMap());
    map->setColorRange(range);
    map->setPenWidth(points.size() > 1000 ? 3.0 : 6.0);
    map->setSamples(points);
    map->attach(&plot);
    showColorBar(plot, range, QStringLiteral("residual (arcsec)"));
    finishPlot(plot);
}

void buildLsfeErrorVectorPlot(QwtPlot &plot, const LsfeResult &lsfe)
{
    requirePositions(lsfe, "LSFE error-vector plot");
    const LsfePositionAngles angles = lsfePositionAngles(lsfe);
    const std::size_t n = angles.rotation_deg.size();
    if (lsfe.x.theta_arcsec.size() != n || lsfe.y.theta_arcsec.size() != n)
        throw std::invalid_argument("LSFE error-vector plot: the X and Y errors do not match the "
                                    + std::to_string(n) + " positions");
    QVector<QwtVectorFieldSample> samples;
    samples.reserve(static_cast<qsizetype>(n));
    double longest_arcsec = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        samples.push_back(QwtVectorFieldSample(angles.rotation_deg[i], angles.tilt_deg[i], lsfe.x.theta_arcsec[i],
                                               lsfe.y.theta_arcsec[i]));
        longest_arcsec = std::max(longest_arcsec, std::hypot(lsfe.x.theta_arcsec[i], lsfe.y.theta_arcsec[i]));
    }
    resetPlot(plot, QStringLiteral("LSFE error vectors (measured - predicted); longest %1 arcsec")
                        .arg(longest_arcsec, 0, 'f', 2),
              kRotationTitle, kTiltTitle);
    auto *field = new QwtPlotVectorField(QStringLiteral("error vector"));
    field->setSamples(samples);
    field->setIndicatorOrigin(QwtPlotVectorField::OriginTail);
    field->setPen(QPen(seriesColor(1), 1.0));
    field->setBrush(seriesColor(1));
    field->setSymbol(new QwtVectorFieldArrow(4.0, 1.0));
    field->setMagnitudeScaleFactor(longest_arcsec > 0.0 ? kLsfeLongestArrowPx / longest_arcsec : 1.0);
    field->setMinArrowLength(0.0);
    field->setMaxArrowLength(kLsfeLongestArrowPx);
    if (n > 400) {
        field->setRasterSize(QSizeF(kLsfeLongestArrowPx, kLsfeLongestArrowPx));
        field->setPaintAttribute(QwtPlotVectorField::FilterVectors, true);
    }
    field->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    field->attach(&plot);
    finishPlot(plot);
}

} // namespace starbench::ui
