#pragma once

#include "core/analysis/sensitivity.h"
#include "ui/plots/sensitivity_curves.h"

class QwtPlot;

namespace starbench::ui {

// Detection probability against magnitude (points), its Wilson interval as error bars, a
// horizontal line at the chosen detection probability and a vertical one at the limiting
// magnitude when there is one (sensitivityDetectionCurve). Throws std::invalid_argument
// when the result has no magnitudes.
void buildSensitivityDetectionPlot(QwtPlot &plot, const SensitivityResult &result);

// The NEA per axis against magnitude (points and lines) with the Cramer-Rao bound of each
// axis beside it (dashed), in px or arcsec, on a logarithmic axis when every value is
// positive (the NEA grows by a factor per magnitude) (sensitivityNeaCurves). Throws
// std::invalid_argument when the result has no magnitudes.
void buildSensitivityNeaPlot(QwtPlot &plot, const SensitivityResult &result, NeaUnit unit = NeaUnit::Arcsec);

} // namespace starbench::ui
