#include "ui/planner/thermal_profile_plot.h"

#include "ui/plots/plot_interaction.h"
#include "ui/plots/plot_style.h"

#include <QPen>
#include <cmath>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>

namespace starbench::ui {

ThermalProfilePlot::ThermalProfilePlot(QWidget *parent) : QwtPlot(parent)
{
    setTitle(tr("Thermal profile: the chamber's setpoint"));
    setAxisTitle(QwtAxis::XBottom, tr("bench time (h)"));
    setAxisTitle(QwtAxis::YLeft, tr("setpoint (°C)"));
    insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
    settling_ = new QwtPlotCurve(tr("settling (estimated)"));
    settling_->setPen(QPen(seriesColor(1), 2.0, Qt::DashLine));
    settling_->setStyle(QwtPlotCurve::Lines);
    settling_->attach(this);
    measuring_ = new QwtPlotCurve(tr("measuring"));
    measuring_->setPen(QPen(seriesColor(0), 4.0));
    measuring_->setStyle(QwtPlotCurve::Lines);
    measuring_->attach(this);
    setMinimumHeight(180);
    view_ = new LivePlotView(*this);
}

void ThermalProfilePlot::showProfile(const std::vector<ThermalPlateauSpan> &spans)
{
    spans_ = spans;
    // Each plateau's segments apart: a NaN between them breaks the line.
    QVector<double> settle_t, settle_c, measure_t, measure_c;
    constexpr double kHourS = 3600.0;
    for (const ThermalPlateauSpan &s : spans) {
        settle_t << s.start_s / kHourS << s.settled_s / kHourS << NAN;
        settle_c << s.setpoint_c << s.setpoint_c << NAN;
        measure_t << s.settled_s / kHourS << s.end_s / kHourS << NAN;
        measure_c << s.setpoint_c << s.setpoint_c << NAN;
    }
    settling_->setSamples(settle_t, settle_c);
    measuring_->setSamples(measure_t, measure_c);
    view_->update();  // keeps an operator's zoom over a new plan
}

} // namespace starbench::ui
