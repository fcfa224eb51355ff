#pragma once

#include "core/units/angle.h"

#include <initializer_list>

namespace starbench {

// Per-axis pair of error terms (3 sigma), X and Y of the sensor frame.
struct AxisErrors {
    Angle x;
    Angle y;
};

// sqrt(sum of squares) of independent error terms (method formula 14).
Angle rootSumSquare(std::initializer_list<Angle> terms);

// The equivalent error when `star_count` stars are used together: sigma / sqrt(N)
// (method formulas 13 and 15). Throws std::invalid_argument for star_count < 1.
Angle scaleToStarCount(Angle single_star_error, int star_count);
AxisErrors scaleToStarCount(AxisErrors single_star_error, int star_count);

// The single-star error per axis from the three independent terms.
AxisErrors combineSingleStar(AxisErrors temporal, AxisErrors high_spatial, AxisErrors low_spatial);

} // namespace starbench
