#pragma once

namespace starbench::hal {

// The collimator that presents a single star at infinity. Threading as for Turntable.
class StarSimulator {
public:
    virtual ~StarSimulator() = default;

    // Throws DeviceFault when the star cannot be lit (lamp failure).
    virtual void setStarOn(bool on) = 0;
    virtual bool isStarOn() const = 0;
    // Stellar magnitude of the presented star (smaller is brighter).
    virtual void setMagnitude(double magnitude) = 0;  // throws DeviceFault if out of range
    virtual double magnitude() const = 0;
};

} // namespace starbench::hal
