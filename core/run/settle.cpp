#include "core/run/settle.h"

#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

constexpr double kArcsecPerDeg = 3600.0;
// Poll times are sums of floating-point periods; a window that falls short by this much spans it.
constexpr double kTimeSlackS = 1e-9;
// A scatter dying down over the window (a ringing): the first half's RMS beyond this many
// times the second half's (white jitter exceeds 2.5 in about 5 % of windows of 11 polls),
// and beyond this share of the threshold.
constexpr double kRingingRatio = 2.5;
constexpr double kRingingFloor = 0.25;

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

SettleAxisStatistics SettleWindow::statistics(hal::TurntableAxis axis) const
{
    SettleAxisStatistics out;
    const std::size_t n = samples_.size();
    if (n < 3)
        return out;
    const auto value = [axis](const Sample &s) {
        return (axis == hal::TurntableAxis::Rotation ? s.position.rotation_deg : s.position.tilt_deg) * kArcsecPerDeg;
    };
    // About the first sample: the positions are degrees, their differences arcseconds.
    const double origin = value(samples_.front());
    const double t0 = samples_.front().time_s;
    double sum_t = 0.0, sum_v = 0.0;
    for (const Sample &s : samples_) {
        sum_t += s.time_s - t0;
        sum_v += value(s) - origin;
    }
    const double mean_t = sum_t / static_cast<double>(n);
    const double mean_v = sum_v / static_cast<double>(n);
    double stt = 0.0, stv = 0.0, svv = 0.0;
    for (const Sample &s : samples_) {
        const double dt = s.time_s - t0 - mean_t;
        const double dv = value(s) - origin - mean_v;
        stt += dt * dt;
        stv += dt * dv;
        svv += dv * dv;
    }
    out.standard_error_arcsec = std::sqrt(svv / static_cast<double>(n - 1) / static_cast<double>(n));
    const double span_s = samples_.back().time_s - t0;
    if (stt > 0.0) {
        const double slope = stv / stt;
        const double residual_variance = std::max(0.0, (svv - slope * stv) / static_cast<double>(n - 2));
        out.motion_arcsec = slope * span_s;
        out.motion_standard_error_arcsec = std::sqrt(residual_variance / stt) * span_s;
    }
    const auto rms = [&](std::size_t begin, std::size_t end) {
        double sum = 0.0, sum_sq = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            const double v = value(samples_[i]) - origin;
            sum += v;
            sum_sq += v * v;
        }
        const double count = static_cast<double>(end - begin);
        return std::sqrt(std::max(0.0, sum_sq / count - (sum / count) * (sum / count)));
    };
    out.first_half_rms_arcsec = rms(0, n / 2);
    out.second_half_rms_arcsec = rms(n - n / 2, n);
    return out;
}

bool SettleWindow::atRest(double threshold_arcsec) const
{
    if (!full())
        return false;
    for (const hal::TurntableAxis axis : {hal::TurntableAxis::Rotation, hal::TurntableAxis::Tilt}) {
        const SettleAxisStatistics s = statistics(axis);
        if (!(std::fabs(s.motion_arcsec) + s.motion_standard_error_arcsec < threshold_arcsec))
            return false;
        if (s.first_half_rms_arcsec > kRingingFloor * threshold_arcsec
            && s.first_half_rms_arcsec > kRingingRatio * s.second_half_rms_arcsec)
            return false;
    }
    return true;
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
        result.rotation = window.statistics(hal::TurntableAxis::Rotation);
        result.tilt = window.statistics(hal::TurntableAxis::Tilt);
        if (window.atRest(criterion.threshold_arcsec)) {
            result.settled = true;
            break;
        }
        if (result.waited_s >= criterion.timeout_s)
            break;
    }
    return result;
}

} // namespace starbench
