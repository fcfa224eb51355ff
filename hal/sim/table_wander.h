#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace starbench::hal::sim {

// The slow wander of the table's real position about the commanded one (servo and
// bearing drift). Each axis is a stationary process with RMS `rms_arcsec` and the
// Ornstein-Uhlenbeck autocorrelation exp(-|dt| / tau), drawn as a sum of sinusoids whose
// angular frequencies sample the OU (Lorentzian) spectrum, one per equal-power band
// (the randomisation method of spectral synthesis), up to 50 / tau. It is a function of
// time and seed alone: the same whichever order the world asks for times in, on either
// clock, and bounded by sqrt(2 * kComponents) * RMS.
//
// The sum is evaluated exactly at the ends of cells tau / 50 long and interpolated
// between them (cubic Hermite on value and slope: within 0.3 % of a component's amplitude
// at the highest frequency), so a capture costs a few multiplications instead of a
// cosine per component. Not thread-safe (the cell is cached): SimWorld's lock guards it.
class TableWander {
public:
    // Throws std::invalid_argument for a negative or non-finite RMS or a non-positive
    // correlation time.
    TableWander(double rms_arcsec, double correlation_time_s, std::uint64_t seed);

    // The offset of the rotation or the tilt at a time, in degrees.
    double rotationOffsetDeg(double time_s) const { return offsetDeg(0, time_s); }
    double tiltOffsetDeg(double time_s) const { return offsetDeg(1, time_s); }

    static constexpr int kComponents = 32;

private:
    struct Component {
        double omega_rad_s;
        double phase_rad;
    };
    // Value and slope of each axis's exact sum at one time.
    struct Knot {
        std::array<double, 2> value{};
        std::array<double, 2> slope_per_s{};
    };
    Knot knotAt(double time_s) const;
    double offsetDeg(std::size_t axis, double time_s) const;

    double amplitude_deg_ = 0.0;  // of each component
    double cell_s_ = 1.0;
    std::array<std::vector<Component>, 2> axes_;
    // The cell last interpolated in, and its two ends.
    mutable std::int64_t cell_index_ = std::numeric_limits<std::int64_t>::min();
    mutable Knot start_;
    mutable Knot end_;
};

} // namespace starbench::hal::sim
