#include "ui/plots/series_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

QVector<double> toVector(const std::vector<double> &values) { return QVector<double>(values.begin(), values.end()); }

// A long series drawn as a line: the aggressive point filter keeps offscreen renders
// (SVG, PDF) at a size set by the plot's pixel width, not by the sample count.
QwtPlotCurve *addLine(QwtPlot &plot, const QString &title, const QColor &colour)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setPen(colour, 1.0);
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->attach(&plot);
    return curve;
}

QString axisName(RouteAxis axis) { return axis == RouteAxis::X ? QStringLiteral("X") : QStringLiteral("Y"); }

QString routeTitle(const HsfeResult &hsfe, std::size_t index)
{
    return QStringLiteral("route %1 (%2)").arg(index + 1).arg(axisName(hsfe.routes[index].axis));
}

void requireRoutes(const HsfeResult &hsfe, const char *what)
{
    if (hsfe.routes.empty())
        throw std::invalid_argument(std::string(what) + ": the HSFE result has no routes");
}

} // namespace

void buildAttitudeResidualPlot(QwtPlot &plot, const StaticTemporalError &te)
{
    if (te.time_s.empty())
        throw std::invalid_argument("attitude residual plot: the static TE has no samples");
    resetPlot(plot, QStringLiteral("Static TE: detrended attitude error"), QStringLiteral("time since start (s)"),
              QStringLiteral("attitude error (arcsec)"));
    QVector<double> time_s;
    time_s.reserve(static_cast<qsizetype>(te.time_s.size()));
    for (double t : te.time_s)
        time_s.push_back(t - te.time_s.front());
    const StaticAxisTemporalError *axes[3] = {&te.x, &te.y, &te.z};
    const char *names[3] = {"X", "Y", "Z"};
    // Z (roll) is several times noisier than X and Y: drawn first, it does not hide them.
    for (int i = 2; i >= 0; --i) {
        if (axes[i]->residual_arcsec.size() != te.time_s.size())
            throw std::invalid_argument(std::string("attitude residual plot: axis ") + names[i] + " has "
                                        + std::to_string(axes[i]->residual_arcsec.size()) + " residuals for "
                                        + std::to_string(te.time_s.size()) + " samples");
        addLine(plot, QString::fromLatin1(names[i]), seriesColor(i))->setSamples(time_s, toVector(axes[i]->residual_arcsec));
    }
    addLegend(plot);
    finishPlot(plot);
}

void buildHsfeResidualPlot(QwtPlot &plot, const HsfeResult &hsfe)
{
    requireRoutes(hsfe, "HSFE residual plot");
    resetPlot(plot, QStringLiteral("HSFE residual along each route"),
              QStringLiteral("commanded position along the route (px)"), QStringLiteral("residual (px)"));
    for (std::size_t i = 0; i < hsfe.routes.size(); ++i)
        addLine(plot, routeTitle(hsfe, i), seriesColor(static_cast<int>(i)))
            ->setSamples(toVector(hsfe.routes[i].position_px), toVector(hsfe.routes[i].residual_px));
    addLegend(plot);
    finishPlot(plot);
}

void buildHsfeEnergyPlot(QwtPlot &plot, const HsfeResult &hsfe)
{
    requireRoutes(hsfe, "HSFE energy plot");
    resetPlot(plot, QStringLiteral("Spot energy along each route"),
              QStringLiteral("commanded position along the route (px)"), QStringLiteral("spot energy (ADU)"));
    for (std::size_t i = 0; i < hsfe.routes.size(); ++i)
        addLine(plot, routeTitle(hsfe, i), seriesColor(static_cast<int>(i)))
            ->setSamples(toVector(hsfe.routes[i].position_px), toVector(hsfe.routes[i].energy_adu));
    addLegend(plot);
    finishPlot(plot);
}

void buildHsfeSCurvePlot(QwtPlot &plot, const HsfeAxisResult &axis)
{
    if (axis.folded_phase.empty() || axis.folded_phase.size() != axis.folded_residual_px.size())
        throw std::invalid_argument("HSFE S-curve plot: axis " + axisName(axis.axis).toStdString()
                                    + " has no folded points (or phases and residuals differ in number)");
    resetPlot(plot, QStringLiteral("HSFE S-curve, %1 axis").arg(axisName(axis.axis)),
              QStringLiteral("sub-pixel phase (fraction of a pixel)"), QStringLiteral("residual (px)"));
    auto *points = new QwtPlotCurve(QStringLiteral("folded residuals"));
    points->setStyle(QwtPlotCurve::NoCurve);
    const QColor point_colour = seriesColor(1);
    points->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(point_colour), QPen(point_colour), QSize(3, 3)));
    points->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    points->setSamples(toVector(axis.folded_phase), toVector(axis.folded_residual_px));
    points->attach(&plot);
    auto *model = new QwtPlotCurve(QStringLiteral("fitted S-curve (%1 harmonic%2)")
                                       .arg(axis.s_curve.harmonics)
                                       .arg(axis.s_curve.harmonics == 1 ? "" : "s"));
    model->setPen(seriesColor(0), 2.0);
    model->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    model->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    model->setSamples(toVector(axis.s_curve.curve_phase), toVector(axis.s_curve.curve_px));
    model->attach(&plot);
    plot.setAxisScale(QwtAxis::XBottom, 0.0, 1.0);
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
