#pragma once

#include <vector>

namespace starbench::hal::sim {

// The motion of one turntable axis as a chain of constant-acceleration segments:
// a trapezoidal (or, for short moves, triangular) velocity profile. Position and
// velocity are exact at any time, so stop() can leave the axis where it really is.
class AxisMotion {
public:
    explicit AxisMotion(double position_deg = 0.0) : rest_deg_(position_deg) {}

    double positionDeg(double time_s) const;
    double velocityDegS(double time_s) const;
    double targetDeg() const { return rest_deg_; }
    // When the last segment ends (the axis is at rest after it).
    double endTimeS() const { return segments_.empty() ? end_s_ : segments_.back().end_s; }
    bool isMoving(double time_s) const { return time_s < endTimeS(); }

    // Plans a move to `target_deg` starting at `now_s`. A move under way is first
    // brought to rest (decelerating), then the new trapezoid runs from there.
    void moveTo(double target_deg, double now_s, double max_speed_deg_s, double accel_deg_s2);
    // Decelerates from the state at `now_s` to rest.
    void stop(double now_s, double accel_deg_s2);
    // Stops dead at the position of `now_s` (emergency stop).
    void halt(double now_s);

private:
    struct Segment {
        double start_s;
        double end_s;
        double p0_deg;
        double v0_deg_s;
        double a_deg_s2;
        double positionAt(double t) const;
    };
    void appendSegment(double duration_s, double accel_deg_s2);
    void dropSegmentsBefore(double now_s);

    std::vector<Segment> segments_;
    double rest_deg_;    // where the axis is, or will be, at rest
    double end_s_ = 0.0;
};

} // namespace starbench::hal::sim
