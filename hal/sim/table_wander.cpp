#include "hal/sim/table_wander.h"

#include "hal/sim/fast_random.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace starbench::hal::sim {
namespace {

// Frequencies above this many times 1/tau carry 1.3 % of the OU power; leaving them out
// keeps the wander smooth below tau / 50 without changing its RMS or its correlation time.
constexpr double kMaxOmegaTimesTau = 50.0;
// Cells of tau / 50: omega * cell <= 1, where cubic Hermite interpolation of a sinusoid
// errs by at most (omega cell)^4 / 384 = 0.3 % of its amplitude (3e-5 arcsec for one
// component of the default wander).
constexpr double kCellsPerTau = 50.0;

} // namespace

TableWander::TableWander(double rms_arcsec, double correlation_time_s, std::uint64_t seed)
{
    if (!std::isfinite(rms_arcsec) || rms_arcsec < 0.0)
        throw std::invalid_argument("turntable wander RMS must be >= 0 arcsec, got " + std::to_string(rms_arcsec));
    if (!std::isfinite(correlation_time_s) || !(correlation_time_s > 0.0))
        throw std::invalid_argument("turntable wander correlation time must be > 0 s, got "
                                    + std::to_string(correlation_time_s));
    cell_s_ = correlation_time_s / kCellsPerTau;
    if (rms_arcsec == 0.0)
        return;
    // Each component a cos(w t + phi) carries a^2 / 2 of the variance.
    amplitude_deg_ = rms_arcsec / 3600.0 * std::sqrt(2.0 / kComponents);
    // The OU spectrum S(w) ~ 1 / (1 + (w tau)^2) has the cumulative share
    // (2 / pi) atan(w tau): w = tan(pi u / 2) / tau for u uniform. One u per band of
    // equal power (stratified) covers the spectrum evenly in every realisation.
    const double u_max = 2.0 / std::numbers::pi * std::atan(kMaxOmegaTimesTau);
    Xoshiro256pp rng(splitMix64(seed ^ 0x5741'4E44'4552ull));  // a stream of its own ("WANDER")
    for (auto &components : axes_) {
        components.reserve(kComponents);
        for (int i = 0; i < kComponents; ++i) {
            const double u = (i + rng.uniform()) / kComponents * u_max;
            const double omega = std::tan(0.5 * std::numbers::pi * u) / correlation_time_s;
            components.push_back({omega, 2.0 * std::numbers::pi * rng.uniform()});
        }
    }
}

TableWander::Knot TableWander::knotAt(double time_s) const
{
    Knot knot;
    for (std::size_t axis = 0; axis < axes_.size(); ++axis) {
        double value = 0.0;
        double slope = 0.0;
        for (const Component &c : axes_[axis]) {
            const double angle = c.omega_rad_s * time_s + c.phase_rad;
            value += std::cos(angle);
            slope -= c.omega_rad_s * std::sin(angle);
        }
        knot.value[axis] = amplitude_deg_ * value;
        knot.slope_per_s[axis] = amplitude_deg_ * slope;
    }
    return knot;
}

double TableWander::offsetDeg(std::size_t axis, double time_s) const
{
    if (amplitude_deg_ == 0.0)
        return 0.0;
    const double cell = std::floor(time_s / cell_s_);
    const auto index = static_cast<std::int64_t>(cell);
    if (index != cell_index_) {
        // Moving on by one cell reuses its end as the new start.
        start_ = index == cell_index_ + 1 ? end_ : knotAt(cell * cell_s_);
        end_ = knotAt((cell + 1.0) * cell_s_);
        cell_index_ = index;
    }
    const double s = time_s / cell_s_ - cell;
    const double s2 = s * s;
    const double s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * start_.value[axis] + (s3 - 2.0 * s2 + s) * cell_s_ * start_.slope_per_s[axis]
           + (3.0 * s2 - 2.0 * s3) * end_.value[axis] + (s3 - s2) * cell_s_ * end_.slope_per_s[axis];
}

} // namespace starbench::hal::sim
