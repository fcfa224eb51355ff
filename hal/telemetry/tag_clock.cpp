#include "hal/telemetry/tag_clock.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal::telemetry {

TagClock::TagClock(std::size_t window, double jump_s) : window_(std::max<std::size_t>(window, 1)), jump_s_(jump_s) {}

double TagClock::map(double tag_s, double wrap_s, double arrival_s, double *latency_s)
{
    bool restart = false;
    if (started_ && wrap_s > 0.0 && tag_s < last_tag_ - wrap_s / 2) {
        wraps_s_ += wrap_s;
    } else if (started_ && tag_s < last_tag_) {  // backwards, not a wrap: a new time base
        wraps_s_ = 0.0;
        restart = true;
    }
    last_tag_ = tag_s;
    const double unwrapped = tag_s + wraps_s_;
    const double difference = arrival_s - unwrapped;
    if (started_ && (restart || std::fabs(difference - offset_) > jump_s_)) {
        recent_.clear();
        next_ = 0;
        ++restarts_;
    }
    if (recent_.size() < window_) {
        recent_.push_back(difference);
    } else {
        recent_[next_] = difference;
        next_ = (next_ + 1) % window_;
    }
    offset_ = *std::min_element(recent_.begin(), recent_.end());
    started_ = true;
    const double bench_s = unwrapped + offset_;
    if (latency_s)
        *latency_s = arrival_s - bench_s;
    return bench_s;
}

} // namespace starbench::hal::telemetry
