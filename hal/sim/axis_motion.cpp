#include "hal/sim/axis_motion.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal::sim {

double AxisMotion::Segment::positionAt(double t) const
{
    const double dt = t - start_s;
    return p0_deg + v0_deg_s * dt + 0.5 * a_deg_s2 * dt * dt;
}

double AxisMotion::positionDeg(double time_s) const
{
    for (const Segment &s : segments_) {
        if (time_s < s.end_s)
            return s.positionAt(std::max(time_s, s.start_s));
    }
    return rest_deg_;
}

double AxisMotion::velocityDegS(double time_s) const
{
    for (const Segment &s : segments_) {
        if (time_s >= s.start_s && time_s < s.end_s)
            return s.v0_deg_s + s.a_deg_s2 * (time_s - s.start_s);
    }
    return 0.0;
}

void AxisMotion::dropSegmentsBefore(double now_s)
{
    std::erase_if(segments_, [now_s](const Segment &s) { return s.end_s <= now_s; });
}

void AxisMotion::appendSegment(double duration_s, double accel_deg_s2)
{
    if (duration_s <= 0.0)
        return;
    const Segment &last = segments_.back();
    const double t_end = last.end_s;
    const double dt = last.end_s - last.start_s;
    Segment next{t_end, t_end + duration_s, last.positionAt(t_end), last.v0_deg_s + last.a_deg_s2 * dt,
                 accel_deg_s2};
    segments_.push_back(next);
}

void AxisMotion::stop(double now_s, double accel_deg_s2)
{
    const double p = positionDeg(now_s);
    const double v = velocityDegS(now_s);
    segments_.clear();
    end_s_ = now_s;
    if (v == 0.0) {
        rest_deg_ = p;
        return;
    }
    const double a = v > 0.0 ? -accel_deg_s2 : accel_deg_s2;
    const double duration = std::fabs(v) / accel_deg_s2;
    segments_.push_back({now_s, now_s + duration, p, v, a});
    rest_deg_ = segments_.back().positionAt(now_s + duration);
}

void AxisMotion::halt(double now_s)
{
    rest_deg_ = positionDeg(now_s);
    segments_.clear();
    end_s_ = now_s;
}

void AxisMotion::moveTo(double target_deg, double now_s, double max_speed_deg_s, double accel_deg_s2)
{
    dropSegmentsBefore(now_s);
    if (isMoving(now_s))
        stop(now_s, accel_deg_s2);
    const double start_s = std::max(now_s, endTimeS());
    const double p0 = rest_deg_;
    const double distance = std::fabs(target_deg - p0);
    rest_deg_ = target_deg;
    if (distance == 0.0)
        return;
    const double dir = target_deg > p0 ? 1.0 : -1.0;
    // Triangular profile when the axis cannot reach full speed within the distance.
    const double v_peak = std::min(max_speed_deg_s, std::sqrt(distance * accel_deg_s2));
    const double t_ramp = v_peak / accel_deg_s2;
    const double t_cruise = (distance - v_peak * t_ramp) / v_peak;
    segments_.push_back({start_s, start_s + t_ramp, p0, 0.0, dir * accel_deg_s2});
    appendSegment(t_cruise, 0.0);
    appendSegment(t_ramp, -dir * accel_deg_s2);
}

} // namespace starbench::hal::sim
