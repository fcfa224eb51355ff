#pragma once

#include "ui/planner/thermal_profile.h"

#include <qwt_plot.h>

class QwtPlotCurve;

namespace starbench::ui {

class LivePlotView;

// The thermal profile of the plan: the chamber's setpoint against bench time, each
// plateau's estimated settling drawn dashed and its measuring solid. Empty for a plan
// without the thermal part. It zooms, pans and exports.
class ThermalProfilePlot : public QwtPlot {
    Q_OBJECT
public:
    explicit ThermalProfilePlot(QWidget *parent = nullptr);
    void showProfile(const std::vector<ThermalPlateauSpan> &spans);
    const std::vector<ThermalPlateauSpan> &spans() const { return spans_; }

private:
    std::vector<ThermalPlateauSpan> spans_;
    QwtPlotCurve *settling_;
    QwtPlotCurve *measuring_;
    LivePlotView *view_;
};

} // namespace starbench::ui
