#pragma once

#include "hal/sim/sim_config.h"

#include <chrono>

namespace starbench::hal::sim {

// The simulated bench's clock, in seconds since the bench was built. In virtual mode it
// moves only when told to (a motion waited for, an exposure taken); in real-time mode it
// is the wall clock, and waiting really waits. Not thread-safe: SimWorld guards it.
class SimClock {
public:
    explicit SimClock(ClockMode mode);

    ClockMode mode() const { return mode_; }
    double nowS() const;
    // Lets `duration_s` pass: advances virtual time, or sleeps in real time.
    void pass(double duration_s);
    // Advances virtual time to `time_s` (no-op if already later, or in real time).
    void advanceTo(double time_s);

private:
    ClockMode mode_;
    double virtual_now_s_ = 0.0;
    std::chrono::steady_clock::time_point start_;
};

} // namespace starbench::hal::sim
