#pragma once

#include "core/analysis/thermal.h"

class QwtPlot;

namespace starbench::ui {

enum class ThermalAxisChoice { X, Y };

// The bias of one axis against the sensor's temperature: each plateau's mean bias, the
// up leg's as circles and the down leg's as triangles, with the linear fit (its leg term
// shown as the two parallel lines) and the quadratic fit through them. Throws
// std::invalid_argument for a result without plateaus.
void buildThermalBiasPlot(QwtPlot &plot, const ThermalResult &thermal, ThermalAxisChoice axis);

} // namespace starbench::ui
