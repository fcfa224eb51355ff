#include "hal/sim/environment_drift.h"

#include <cmath>
#include <numbers>

namespace starbench::hal::sim {

double slowDrift(double amplitude, double period_s, double time_s)
{
    if (amplitude == 0.0)
        return 0.0;
    return amplitude * std::sin(2.0 * std::numbers::pi * time_s / period_s);
}

double laggedDrift(double amplitude, double period_s, double tau_s, double time_s)
{
    if (amplitude == 0.0)
        return 0.0;
    if (!(tau_s > 0.0))
        return slowDrift(amplitude, period_s, time_s);
    // y = A / (1 + (w tau)^2) * (sin wt - w tau cos wt + w tau e^(-t / tau)).
    const double w = 2.0 * std::numbers::pi / period_s;
    const double wt = w * tau_s;
    const double transient = time_s > 0.0 ? std::exp(-time_s / tau_s) : 1.0;
    return amplitude / (1.0 + wt * wt) * (std::sin(w * time_s) - wt * std::cos(w * time_s) + wt * transient);
}

} // namespace starbench::hal::sim
