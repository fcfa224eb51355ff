#include "core/run/settle.h"

#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

constexpr double kArcsecPerDeg = 3600.0;
// Poll times are sums of floating-point periods; a window that falls short by this much spans it.
constexpr double kTimeSlackS = 1e-9;

} // namespace

void SettleWindow::add(double time_s, const hal::TurntablePosition &position)
{
    samples_.push_back({time_s, position});
    // Drop the oldest sample while the rest still span the window.
    while (samples_.size() > 2 && time_s - samples_[1].time_s >= window_s_ - kTimeSlackS)
        samples_.pop_front();
}

bool SettleWindow::full() const
{
    return samples_.size() >= 2 && samples_.back().time_s - samples_.front().time_s >= window_s_ - kTimeSlackS;
}

double SettleWindow::rotationSpreadArcsec() const
{
    if (samples_.empty())
        return 0.0;
    const auto [lo, hi] = std::minmax_element(samples_.begin(), samples_.end(), [](const Sample &a, const Sample &b) {
        return a.position.rotation_deg < b.position.rotation_deg;
    });
    return (hi->position.rotation_deg - lo->position.rotation_deg) * kArcsecPerDeg;
}

double SettleWindow::tiltSpreadArcsec() const
{
    if (samples_.empty())
        return 0.0;
    const auto [lo, hi] = std::minmax_element(samples_.begin(), samples_.end(), [](const Sample &a, const Sample &b) {
        return a.position.tilt_deg < b.position.tilt_deg;
    });
    return (hi->position.tilt_deg - lo->position.tilt_deg) * kArcsecPerDeg;
}

hal::TurntablePosition SettleWindow::mean() const
{
    hal::TurntablePosition sum;
    for (const Sample &s : samples_) {
        sum.rotation_deg += s.position.rotation_deg;
        sum.tilt_deg += s.position.tilt_deg;
    }
    const double n = std::max<double>(1.0, static_cast<double>(samples_.size()));
    return {sum.rotation_deg / n, sum.tilt_deg / n};
}

SettleResult waitUntilSettled(hal::Turntable &turntable, hal::Clock &clock, const SettleCriterion &criterion,
                              const std::function<bool()> &should_stop)
{
    SettleWindow window(criterion.window_s);
    SettleResult result;
    const double period_s = 1.0 / criterion.poll_hz;
    const double start_s = clock.nowS();
    // Polls are scheduled from the start, so a slow status() does not stretch the period.
    for (long long poll = 0;; ++poll) {
        if (should_stop && should_stop()) {
            result.stopped_early = true;
            break;
        }
        clock.sleepFor(start_s + static_cast<double>(poll) * period_s - clock.nowS());
        const hal::TurntableStatus status = turntable.status();
        if (status.faulted)
            throw hal::DeviceFault("turntable fault while settling: " + status.fault_text);
        const double now_s = clock.nowS();
        window.add(now_s, status.position);
        result.waited_s = now_s - start_s;
        result.rotation_spread_arcsec = window.rotationSpreadArcsec();
        result.tilt_spread_arcsec = window.tiltSpreadArcsec();
        result.mean = window.mean();
        if (window.full() && result.rotation_spread_arcsec < criterion.threshold_arcsec
            && result.tilt_spread_arcsec < criterion.threshold_arcsec) {
            result.settled = true;
            break;
        }
        if (result.waited_s >= criterion.timeout_s)
            break;
    }
    return result;
}

} // namespace starbench
