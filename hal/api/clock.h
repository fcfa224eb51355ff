#pragma once

namespace starbench::hal {

// The bench's clock, in seconds. On a real bench it is the wall clock; on a simulated
// bench with a virtual clock, time moves only with motion, exposures and sleepFor, so a
// procedure that waits (settling, a fixed-rate series) runs as fast as the CPU allows.
// Threading: may be called from any thread.
class Clock {
public:
    virtual ~Clock() = default;
    virtual double nowS() const = 0;
    // Lets `duration_s` pass (sleeps, or advances virtual time). Negative: no-op.
    virtual void sleepFor(double duration_s) = 0;
};

} // namespace starbench::hal
