#pragma once

#include <optional>
#include <vector>

namespace starbench::hal {

// A star of the static multi-star pattern: its unit direction in the simulator's own
// frame (the reference frame of the attitude), +Z out along the boresight when the
// sensor looks straight in.
struct CatalogueStar {
    int id = 0;
    double x = 0.0;
    double y = 0.0;
    double z = 1.0;
    double magnitude = 6.0;
};

// The magnitudes a star simulator can present: brightest <= faintest (a smaller magnitude
// is brighter).
struct MagnitudeRange {
    double brightest = 0.0;
    double faintest = 0.0;
};

enum class StarSimulatorMode {
    SingleStar,     // the collimator: one star at infinity along the bench axis
    StaticPattern,  // the static optical simulator: a fixed pattern of stars (13 in the method)
};

// The star simulator: a collimator presenting a single star at infinity, and a static
// multi-star pattern. Threading as for Turntable.
class StarSimulator {
public:
    virtual ~StarSimulator() = default;

    virtual void setMode(StarSimulatorMode mode) = 0;
    virtual StarSimulatorMode mode() const = 0;
    // The stars of the static pattern, in the simulator's frame.
    virtual std::vector<CatalogueStar> catalogue() const = 0;

    // Throws DeviceFault when the star cannot be lit (lamp failure).
    virtual void setStarOn(bool on) = 0;
    virtual bool isStarOn() const = 0;
    // Stellar magnitude of the presented star (smaller is brighter).
    virtual void setMagnitude(double magnitude) = 0;  // throws DeviceFault if out of range
    virtual double magnitude() const = 0;
    // The range setMagnitude accepts, as the device states it; nothing when it cannot say.
    virtual std::optional<MagnitudeRange> magnitudeRange() const = 0;
};

} // namespace starbench::hal
