#include "ui/plots/te_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_spectrocurve.h>
#include <qwt_point_3d.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

double sigmaOf(const TePositionSummary &p, TeSigmaComponent component)
{
    switch (component) {
    case TeSigmaComponent::X:
        return p.sigma_x_px;
    case TeSigmaComponent::Y:
        return p.sigma_y_px;
    case TeSigmaComponent::Isotropic:
        break;
    }
    return std::sqrt(0.5 * (p.sigma_x_px * p.sigma_x_px + p.sigma_y_px * p.sigma_y_px));
}

QString componentLabel(TeSigmaComponent component)
{
    switch (component) {
    case TeSigmaComponent::X:
        return QStringLiteral("σx (px)");
    case TeSigmaComponent::Y:
        return QStringLiteral("σy (px)");
    case TeSigmaComponent::Isotropic:
        break;
    }
    return QStringLiteral("σ = √((σx² + σy²) / 2) (px)");
}

QwtPlotCurve *addPointSeries(QwtPlot &plot, const QString &title, const QColor &colour, int symbol_size,
                             QwtPlotCurve::CurveStyle style)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setStyle(style);
    curve->setPen(colour, 1.0);
    curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(symbol_size, symbol_size)));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, style != QwtPlotCurve::NoCurve);
    curve->attach(&plot);
    return curve;
}

} // namespace

void buildTeSigmaMapPlot(QwtPlot &plot, std::span<const TePositionSummary> positions, TeSigmaComponent component)
{
    if (positions.empty())
        throw std::invalid_argument("TE sigma map: no positions");
    resetPlot(plot, QStringLiteral("TE sigma map over the detector"), QStringLiteral("detector x (px)"),
              QStringLiteral("detector y (px)"));
    plot.axisScaleEngine(QwtAxis::YLeft)->setAttribute(QwtScaleEngine::Inverted, true);
    QVector<QwtPoint3D> points;
    QVector<double> sigmas;
    for (const TePositionSummary &p : positions) {
        points.push_back(QwtPoint3D(p.mean_x_px, p.mean_y_px, sigmaOf(p, component)));
        sigmas.push_back(points.back().z());
    }
    const QwtInterval range = valueRange(sigmas.constData(), static_cast<int>(sigmas.size()));
    auto *map = new QwtPlotSpectroCurve(componentLabel(component));
    map->setColorMap(makeValueColorMap());
    map->setColorRange(range);
    map->setPenWidth(7.0);
    map->setSamples(points);
    map->attach(&plot);
    showColorBar(plot, range, componentLabel(component));
    finishPlot(plot);
}

void buildTeSigmaPerPositionPlot(QwtPlot &plot, std::span<const TePositionSummary> positions)
{
    if (positions.empty())
        throw std::invalid_argument("TE sigma per position: no positions");
    resetPlot(plot, QStringLiteral("TE sigma per position"), QStringLiteral("position (step index)"),
              QStringLiteral("sigma (px)"));
    QVector<double> step, sigma_x, sigma_y;
    for (const TePositionSummary &p : positions) {
        step.push_back(p.step_index);
        sigma_x.push_back(p.sigma_x_px);
        sigma_y.push_back(p.sigma_y_px);
    }
    addPointSeries(plot, QStringLiteral("sigma x"), seriesColor(0), 5, QwtPlotCurve::Lines)->setSamples(step, sigma_x);
    addPointSeries(plot, QStringLiteral("sigma y"), seriesColor(1), 5, QwtPlotCurve::Lines)->setSamples(step, sigma_y);
    addLegend(plot);
    finishPlot(plot);
}

void buildTeDeviationScatterPlot(QwtPlot &plot, std::span<const std::vector<CentroidSample>> positions)
{
    QVector<double> dx, dy;
    for (const auto &samples : positions) {
        if (samples.empty())
            continue;
        double mean_x = 0.0, mean_y = 0.0;
        for (const CentroidSample &s : samples) {
            mean_x += s.x_px;
            mean_y += s.y_px;
        }
        mean_x /= static_cast<double>(samples.size());
        mean_y /= static_cast<double>(samples.size());
        for (const CentroidSample &s : samples) {
            dx.push_back(s.x_px - mean_x);
            dy.push_back(s.y_px - mean_y);
        }
    }
    if (dx.isEmpty())
        throw std::invalid_argument("TE deviation scatter: no position has a centroid");
    resetPlot(plot, QStringLiteral("Centroid deviations from each position's mean"),
              QStringLiteral("x deviation (px)"), QStringLiteral("y deviation (px)"));
    addPointSeries(plot, QStringLiteral("centroids"), seriesColor(1), 3, QwtPlotCurve::NoCurve)->setSamples(dx, dy);
    finishPlot(plot);
}

} // namespace starbench::ui
