#pragma once

#include "hal/api/clock.h"
#include "hal/api/turntable.h"

#include <deque>
#include <functional>

namespace starbench {

// When a table counts as settled: the readbacks of the last `window_s`, polled at
// `poll_hz`, spread (peak to peak) less than `threshold_arcsec` on both axes.
struct SettleCriterion {
    double threshold_arcsec = 0.3;
    double window_s = 0.2;
    double poll_hz = 50.0;
    double timeout_s = 10.0;
};

// The readbacks of the last `window_s` of bench time: the shortest run of the newest
// samples that spans at least the window.
class SettleWindow {
public:
    explicit SettleWindow(double window_s) : window_s_(window_s) {}
    void add(double time_s, const hal::TurntablePosition &position);
    // The samples span the whole window.
    bool full() const;
    double rotationSpreadArcsec() const;
    double tiltSpreadArcsec() const;
    hal::TurntablePosition mean() const;

private:
    struct Sample {
        double time_s;
        hal::TurntablePosition position;
    };
    double window_s_;
    std::deque<Sample> samples_;
};

struct SettleResult {
    bool settled = false;
    bool stopped_early = false;           // should_stop() said so
    hal::TurntablePosition mean;          // of the last window's readbacks
    double rotation_spread_arcsec = 0.0;  // of the last window
    double tilt_spread_arcsec = 0.0;
    double waited_s = 0.0;                // bench time from the first readback to the verdict
};

// Polls turntable.status().position at criterion.poll_hz on the bench clock until the
// criterion holds, the timeout passes or should_stop() returns true (checked before each
// poll). Throws hal::DeviceFault from the table, and when it reports a latched fault.
SettleResult waitUntilSettled(hal::Turntable &turntable, hal::Clock &clock, const SettleCriterion &criterion,
                              const std::function<bool()> &should_stop = {});

} // namespace starbench
