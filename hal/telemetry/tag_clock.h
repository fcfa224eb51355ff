#pragma once

// Carries a sensor's time tags onto the bench clock. A counter that wraps is unwrapped;
// the offset between the two clocks is the smallest (arrival - tag) seen over the last
// `window` frames, so the frame that came fastest defines it and a slow frame shows as
// latency rather than moving the clock. A tag that goes backwards (other than a wrap), or
// jumps by more than `jump_s` from what the offset predicts (a sensor reset, a new time
// base), starts the estimate again.
#include <cstddef>
#include <vector>

namespace starbench::hal::telemetry {

class TagClock {
public:
    explicit TagClock(std::size_t window = 64, double jump_s = 1.0);
    // The bench time of a frame tagged `tag_s` (wrapping every `wrap_s`, 0: never) whose
    // last byte arrived at `arrival_s` on the bench clock. `latency_s`: arrival - result, >= 0.
    double map(double tag_s, double wrap_s, double arrival_s, double *latency_s);
    double offsetS() const { return offset_; }
    std::size_t restarts() const { return restarts_; }

private:
    std::size_t window_;
    double jump_s_;
    std::vector<double> recent_;  // arrival - unwrapped tag, ring
    std::size_t next_ = 0;
    double offset_ = 0.0;
    bool started_ = false;
    double last_tag_ = 0.0;
    double wraps_s_ = 0.0;
    std::size_t restarts_ = 0;
};

} // namespace starbench::hal::telemetry
