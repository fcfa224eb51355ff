#pragma once

#include <cmath>
#include <compare>
#include <numbers>

namespace starbench {

// A plane angle. Stored in radians; constructed and read only through named units, so
// that no bare double can be taken for the wrong one.
class Angle {
public:
    constexpr Angle() = default;

    static constexpr Angle radians(double value) { return Angle(value); }
    static constexpr Angle degrees(double value) { return Angle(value * kRadPerDeg); }
    static constexpr Angle arcseconds(double value) { return Angle(value * kRadPerArcsec); }

    constexpr double inRadians() const { return rad_; }
    constexpr double inDegrees() const { return rad_ / kRadPerDeg; }
    constexpr double inArcseconds() const { return rad_ / kRadPerArcsec; }

    constexpr Angle operator-() const { return Angle(-rad_); }
    constexpr Angle operator+(Angle other) const { return Angle(rad_ + other.rad_); }
    constexpr Angle operator-(Angle other) const { return Angle(rad_ - other.rad_); }
    constexpr Angle operator*(double factor) const { return Angle(rad_ * factor); }
    constexpr Angle operator/(double divisor) const { return Angle(rad_ / divisor); }
    constexpr double operator/(Angle other) const { return rad_ / other.rad_; }
    constexpr Angle &operator+=(Angle other) { rad_ += other.rad_; return *this; }
    constexpr Angle &operator-=(Angle other) { rad_ -= other.rad_; return *this; }
    constexpr auto operator<=>(const Angle &) const = default;

    static constexpr double kRadPerDeg = std::numbers::pi / 180.0;
    static constexpr double kRadPerArcsec = kRadPerDeg / 3600.0;

private:
    constexpr explicit Angle(double rad) : rad_(rad) {}
    double rad_ = 0.0;
};

constexpr Angle operator*(double factor, Angle angle) { return angle * factor; }

inline Angle abs(Angle angle) { return Angle::radians(std::fabs(angle.inRadians())); }

} // namespace starbench
