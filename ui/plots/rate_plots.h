#pragma once

#include "core/analysis/rate.h"
#include "ui/plots/rate_curves.h"

class QwtPlot;

namespace starbench::ui {

// The rate plots, one series per axis of the sweeps (rateCurves), against the rate on a
// logarithmic axis (the rates span two decades). Each throws std::invalid_argument when
// the result has no rates.

// The mean error along the star's motion against rate; the title gives the lag as a time
// offset with its interval, the figure the slope of this error against the star's speed is.
void buildRateErrorPlot(QwtPlot &plot, const RateResult &result);

// The 3 sigma noise about the fitted motion against rate, X solid and Y dashed per axis.
void buildRateNoisePlot(QwtPlot &plot, const RateResult &result);

// The share of samples tracked against rate, the tracking threshold as a horizontal line
// and, where tracking was lost, the rate of loss as a vertical one.
void buildRateTrackingPlot(QwtPlot &plot, const RateResult &result);

} // namespace starbench::ui
