#pragma once

#include "core/analysis/hsfe.h"
#include "core/analysis/static_temporal_error.h"

class QwtPlot;

namespace starbench::ui {

// The static TE's detrended attitude error per axis (X, Y, Z residuals, arcsec) against
// the time since the first sample. Throws std::invalid_argument for an empty series.
void buildAttitudeResidualPlot(QwtPlot &plot, const StaticTemporalError &te);

// The HSFE residual (raw residual minus the route's trend, px) of every route against the
// commanded position along the route's axis, one curve per route. Throws
// std::invalid_argument when there are no routes.
void buildHsfeResidualPlot(QwtPlot &plot, const HsfeResult &hsfe);

// The spot energy (ADU) along every route, one curve per route: a drop marks a spot that
// lost signal (vignetting, a bad pixel) and biases the residual there. Throws
// std::invalid_argument when there are no routes.
void buildHsfeEnergyPlot(QwtPlot &plot, const HsfeResult &hsfe);

// One axis's S-curve: every route's residual folded over the sub-pixel phase (points)
// and the fitted harmonic model (line). Throws std::invalid_argument for an axis with no
// folded points.
void buildHsfeSCurvePlot(QwtPlot &plot, const HsfeAxisResult &axis);

} // namespace starbench::ui
