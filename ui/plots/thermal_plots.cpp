#include "ui/plots/thermal_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <algorithm>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

QwtPlotCurve *addCurve(QwtPlot &plot, const QString &title, const QColor &colour, QwtSymbol::Style symbol,
                       Qt::PenStyle line)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    if (symbol == QwtSymbol::NoSymbol) {
        curve->setStyle(QwtPlotCurve::Lines);
        curve->setPen(QPen(colour, 1.5, line));
        curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    } else {
        curve->setStyle(QwtPlotCurve::NoCurve);
        curve->setSymbol(new QwtSymbol(symbol, QBrush(colour), QPen(colour), QSize(9, 9)));
        curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    }
    curve->attach(&plot);
    return curve;
}

} // namespace

void buildThermalBiasPlot(QwtPlot &plot, const ThermalResult &t, ThermalAxisChoice choice)
{
    if (t.plateaus.empty())
        throw std::invalid_argument("thermal bias plot: no plateaus");
    const bool x = choice == ThermalAxisChoice::X;
    const ThermalAxis &a = x ? t.x : t.y;
    resetPlot(plot, x ? QStringLiteral("Bias X against the sensor's temperature") : QStringLiteral("Bias Y against the sensor's temperature"),
              QStringLiteral("sensor temperature (°C)"), QStringLiteral("bias (arcsec)"));
    QVector<double> up_t, up_b, down_t, down_b;
    double t_min = t.plateaus.front().sensor_temperature_c, t_max = t_min;
    const double h = std::isfinite(a.hysteresis_arcsec) ? a.hysteresis_arcsec : 0.0;
    // The plateau means average over the positions, so the fits' per-position intercepts
    // average to one: the offset that centres each fit on the points.
    double linear_offset = 0.0, quadratic_offset = 0.0;
    for (const ThermalPlateau &p : t.plateaus) {
        const double bias = x ? p.bias_x_arcsec : p.bias_y_arcsec;
        const double dt = p.sensor_temperature_c - t.reference_temperature_c;
        (p.down_leg ? down_t : up_t).push_back(p.sensor_temperature_c);
        (p.down_leg ? down_b : up_b).push_back(bias);
        t_min = std::min(t_min, p.sensor_temperature_c);
        t_max = std::max(t_max, p.sensor_temperature_c);
        linear_offset += bias - a.coefficient_arcsec_per_c * dt - (p.down_leg ? h : 0.0);
        quadratic_offset += bias - a.quadratic_slope_arcsec_per_c * dt - a.quadratic_arcsec_per_c2 * dt * dt;
    }
    linear_offset /= static_cast<double>(t.plateaus.size());
    quadratic_offset /= static_cast<double>(t.plateaus.size());
    addCurve(plot, QStringLiteral("up leg"), seriesColor(0), QwtSymbol::Ellipse, Qt::SolidLine)->setSamples(up_t, up_b);
    if (!down_t.isEmpty())
        addCurve(plot, QStringLiteral("down leg"), seriesColor(1), QwtSymbol::Triangle, Qt::SolidLine)
            ->setSamples(down_t, down_b);
    constexpr int kSamples = 41;
    QVector<double> fit_t, linear_up, linear_down, quadratic;
    for (int i = 0; i < kSamples; ++i) {
        const double temperature_c = t_min + (t_max - t_min) * i / (kSamples - 1);
        const double dt = temperature_c - t.reference_temperature_c;
        fit_t.push_back(temperature_c);
        linear_up.push_back(linear_offset + a.coefficient_arcsec_per_c * dt);
        linear_down.push_back(linear_offset + a.coefficient_arcsec_per_c * dt + h);
        quadratic.push_back(quadratic_offset + a.quadratic_slope_arcsec_per_c * dt + a.quadratic_arcsec_per_c2 * dt * dt);
    }
    if (std::isfinite(a.coefficient_arcsec_per_c)) {
        addCurve(plot, QStringLiteral("linear fit, %1 arcsec/°C").arg(a.coefficient_arcsec_per_c, 0, 'f', 4), seriesColor(2),
                 QwtSymbol::NoSymbol, Qt::SolidLine)
            ->setSamples(fit_t, linear_up);
        if (!down_t.isEmpty() && h != 0.0)
            addCurve(plot, QStringLiteral("linear fit, down leg (+%1 arcsec)").arg(h, 0, 'f', 3), seriesColor(2),
                     QwtSymbol::NoSymbol, Qt::DashLine)
                ->setSamples(fit_t, linear_down);
    }
    if (std::isfinite(a.quadratic_arcsec_per_c2))
        addCurve(plot, QStringLiteral("quadratic fit"), seriesColor(3), QwtSymbol::NoSymbol, Qt::DotLine)
            ->setSamples(fit_t, quadratic);
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
