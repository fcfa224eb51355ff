#pragma once

#include "ui/planner/plan_statistics.h"

#include <qwt_plot.h>

class QwtPlotHistogram;

namespace starbench::ui {

class LivePlotView;

// The sub-pixel phase histogram: how many planned spot positions fall at each fractional
// x and y pixel phase. It zooms, pans and exports; a zoom holds over new plans.
class PhaseHistogramPlot : public QwtPlot {
    Q_OBJECT
public:
    explicit PhaseHistogramPlot(QWidget *parent = nullptr);
    void showHistogram(const PhaseHistogram &histogram);
    const PhaseHistogram &histogram() const { return histogram_; }

private:
    PhaseHistogram histogram_;
    QwtPlotHistogram *x_;
    QwtPlotHistogram *y_;
    LivePlotView *view_;
};

} // namespace starbench::ui
