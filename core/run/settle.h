#pragma once

#include "hal/api/clock.h"
#include "hal/api/turntable.h"

#include <deque>
#include <functional>

namespace starbench {

// When a table counts as settled: the readbacks of the last `window_s`, polled at
// `poll_hz`, filtered, show the table at rest within `threshold_arcsec` on both axes
// (SettleWindow::atRest): a straight line fitted to the window moves less than the
// threshold across it, by more than its own standard error, and the scatter is not dying
// down (a ringing). White jitter of the readback averages out; a table still moving or
// ringing does not.
struct SettleCriterion {
    double threshold_arcsec = 0.3;
    double window_s = 0.2;
    double poll_hz = 50.0;
    double timeout_s = 10.0;
};

// The filtered readback of one axis over a settle window (arcsec).
struct SettleAxisStatistics {
    double standard_error_arcsec = 0.0;  // of the window's mean: sample std / sqrt(n)
    // The least-squares line through the window (readback against time): how far it moves
    // from the first sample's time to the last, and the standard error of that.
    double motion_arcsec = 0.0;
    double motion_standard_error_arcsec = 0.0;
    // RMS about their own means of the first and the second half of the window.
    double first_half_rms_arcsec = 0.0;
    double second_half_rms_arcsec = 0.0;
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
    SettleAxisStatistics statistics(hal::TurntableAxis axis) const;
    // Full, and on both axes: |motion| + its standard error < threshold (the line, and so
    // the mean, known to be at rest); and the first half's RMS is not both above a quarter
    // of the threshold and above 2.5 times the second half's (a ringing dying down; white
    // jitter has the same RMS in both halves). At rest with white jitter of RMS j over n
    // polls the motion's standard error is about 3.5 j / sqrt(n): with the default 11 polls
    // a table with 0.2" of jitter settles within a few polls, and a longer window settles
    // a noisier one.
    bool atRest(double threshold_arcsec) const;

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
    double rotation_spread_arcsec = 0.0;  // of the last window, peak to peak
    double tilt_spread_arcsec = 0.0;
    SettleAxisStatistics rotation;        // of the last window, filtered
    SettleAxisStatistics tilt;
    double waited_s = 0.0;                // bench time from the first readback to the verdict
};

// Polls turntable.status().position at criterion.poll_hz on the bench clock until the
// criterion holds, the timeout passes or should_stop() returns true (checked before each
// poll). Throws hal::DeviceFault from the table, and when it reports a latched fault.
SettleResult waitUntilSettled(hal::Turntable &turntable, hal::Clock &clock, const SettleCriterion &criterion,
                              const std::function<bool()> &should_stop = {});

} // namespace starbench
