#pragma once

namespace starbench::hal::sim {

// The slow drift of a lab quantity about its mean: amplitude * sin(2 pi t / period).
// Zero for a zero amplitude.
double slowDrift(double amplitude, double period_s, double time_s);

// What a first-order lag of time constant `tau_s` makes of slowDrift, starting in
// equilibrium at t = 0 (y(0) = 0): the solution of dy/dt = (slowDrift(t) - y) / tau.
// For tau = 0 it is slowDrift itself. Closed form, so it is exact on either clock and
// in any order of times.
double laggedDrift(double amplitude, double period_s, double tau_s, double time_s);

} // namespace starbench::hal::sim
