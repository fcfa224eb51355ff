#pragma once

#include "hal/api/turntable.h"

namespace starbench {

// Time one axis takes to travel `distance_deg` from rest to rest: accelerate, cruise at
// the maximum speed, decelerate (trapezoid); a move too short to reach the maximum speed
// is a triangle, 2 sqrt(d / a). Throws std::invalid_argument when the speed or the
// acceleration is not positive.
double axisMoveTimeS(double distance_deg, double max_speed_deg_s, double acceleration_deg_s2);

// Both axes move at once with the same profile, so a move lasts as long as its longer
// axis: axisMoveTimeS(maxAxisDistanceDeg(from, to), ...).
double moveTimeS(const hal::TurntablePosition &from, const hal::TurntablePosition &to,
                 double max_speed_deg_s, double acceleration_deg_s2);

// The larger of the two axis distances (Chebyshev distance), degrees.
double maxAxisDistanceDeg(const hal::TurntablePosition &from, const hal::TurntablePosition &to);

} // namespace starbench
