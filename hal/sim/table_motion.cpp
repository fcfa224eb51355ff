#include "hal/sim/table_motion.h"

#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace starbench::hal::sim {
namespace {

// The ringing is "settled" once its envelope falls below this.
constexpr double kSettledArcsec = 0.05;

} // namespace

TableMotion::TableMotion(const TurntableConfig &config, std::uint64_t wander_seed)
    : config_(config), wander_(config.wander_rms_arcsec, config.wander_correlation_time_s, wander_seed)
{
}

void TableMotion::advanceTo(double now_s)
{
    if (home_pending_ && !isMoving(now_s) && !pending_fault_) {
        homed_ = true;
        home_pending_ = false;
    }
    if (pending_fault_ && now_s >= pending_fault_->at_s) {
        home_pending_ = false;
        faulted_ = true;
        fault_text_ = pending_fault_->fault.text;
        fault_class_ = pending_fault_->fault.fault_class;
        pending_fault_.reset();
    }
}

void TableMotion::checkCommandable(const TurntablePosition &target) const
{
    if (faulted_)
        throw DeviceFault("turntable is faulted (" + fault_text_ + "); clear the fault first");
    if (!std::isfinite(target.rotation_deg) || !std::isfinite(target.tilt_deg))
        throw DeviceFault("turntable target is not a finite angle");
    const TurntableLimits &lim = config_.limits;
    if (!lim.contains(target)) {
        std::ostringstream msg;
        msg << "turntable target (rotation " << target.rotation_deg << " deg, tilt " << target.tilt_deg
            << " deg) is outside the soft limits (rotation " << lim.rotation_min_deg << ".." << lim.rotation_max_deg
            << " deg, tilt " << lim.tilt_min_deg << ".." << lim.tilt_max_deg << " deg)";
        throw DeviceFault(msg.str());
    }
}

std::optional<TableMotion::LatchedFault> TableMotion::limitGoal(const TurntablePosition &target,
                                                                const FaultConfig &faults, TurntablePosition &goal) const
{
    const TurntablePosition from{rotation_.targetDeg(), tilt_.targetDeg()};
    // The share of the travel after which the move stops, and why.
    double fraction = 1.0;
    std::optional<LatchedFault> fault;
    auto stop_at = [&](double f, std::string text, FaultClass fault_class = FaultClass::Operator) {
        if (!fault || f < fraction) {
            fraction = f;
            fault = LatchedFault{std::move(text), fault_class};
        }
    };
    auto reached_text = [](const char *axis, double at_deg) {
        std::ostringstream text;
        text << axis << " hard limit reached at " << at_deg << " deg";
        return text.str();
    };
    // A hard limit on the way: the axis stops on it, the other the same share of its way.
    auto check_axis = [&](const char *axis, double start, double end, double lo, double hi) {
        if (end >= lo && end <= hi)
            return;
        const double limit = end > hi ? hi : lo;
        const double f = end == start ? 0.0 : std::clamp((limit - start) / (end - start), 0.0, 1.0);
        stop_at(f, reached_text(axis, start + f * (end - start)));
    };
    const TurntableLimits &hard = config_.hard_limits;
    check_axis("rotation", from.rotation_deg, target.rotation_deg, hard.rotation_min_deg, hard.rotation_max_deg);
    check_axis("tilt", from.tilt_deg, target.tilt_deg, hard.tilt_min_deg, hard.tilt_max_deg);

    const double f_fault = std::clamp(faults.move_fault_fraction, 0.0, 1.0);
    if (faults.turntable_stall)
        stop_at(f_fault, "stall: the axis stopped moving", FaultClass::Transient);
    else if (faults.turntable_following_error)
        stop_at(f_fault, "following error exceeded");
    else if (faults.turntable_limit_hit) {
        // The switch of the axis with the longer travel trips part of the way.
        const bool rotation = std::fabs(target.rotation_deg - from.rotation_deg)
                              >= std::fabs(target.tilt_deg - from.tilt_deg);
        const double start = rotation ? from.rotation_deg : from.tilt_deg;
        const double end = rotation ? target.rotation_deg : target.tilt_deg;
        stop_at(f_fault, reached_text(rotation ? "rotation" : "tilt", start + f_fault * (end - start)));
    }
    if (fault) {
        goal.rotation_deg = from.rotation_deg + fraction * (target.rotation_deg - from.rotation_deg);
        goal.tilt_deg = from.tilt_deg + fraction * (target.tilt_deg - from.tilt_deg);
    }
    return fault;
}

void TableMotion::plan(const TurntablePosition &target, double now_s, const FaultConfig &faults)
{
    TurntablePosition goal = target;
    const std::optional<LatchedFault> fault = limitGoal(target, faults, goal);
    rotation_.moveTo(goal.rotation_deg, now_s, config_.max_speed_deg_s, config_.acceleration_deg_s2);
    tilt_.moveTo(goal.tilt_deg, now_s, config_.max_speed_deg_s, config_.acceleration_deg_s2);
    // The fault latches when the table comes to rest there.
    if (fault)
        pending_fault_ = PendingFault{std::max(now_s, motionEndS()), *fault};
}

void TableMotion::moveTo(const TurntablePosition &target, double now_s, const FaultConfig &faults)
{
    advanceTo(now_s);
    checkCommandable(target);
    home_pending_ = false;
    plan(target, now_s, faults);
}

void TableMotion::jog(TurntableAxis axis, double delta_deg, double now_s, const FaultConfig &faults)
{
    TurntablePosition target{rotation_.targetDeg(), tilt_.targetDeg()};
    (axis == TurntableAxis::Rotation ? target.rotation_deg : target.tilt_deg) += delta_deg;
    moveTo(target, now_s, faults);
}

void TableMotion::home(double now_s, const FaultConfig &faults)
{
    moveTo({0.0, 0.0}, now_s, faults);
    home_pending_ = true;
}

void TableMotion::stop(double now_s)
{
    advanceTo(now_s);
    rotation_.stop(now_s, config_.acceleration_deg_s2);
    tilt_.stop(now_s, config_.acceleration_deg_s2);
    pending_fault_.reset();
    home_pending_ = false;
}

void TableMotion::emergencyStop(double now_s)
{
    rotation_.halt(now_s);
    tilt_.halt(now_s);
    pending_fault_.reset();
    home_pending_ = false;
    faulted_ = true;
    fault_text_ = "emergency stop";
    fault_class_ = FaultClass::Operator;
}

void TableMotion::clearFault(double now_s)
{
    advanceTo(now_s);
    faulted_ = false;
    fault_text_.clear();
    fault_class_ = FaultClass::None;
}

void TableMotion::setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2)
{
    if (!(max_speed_deg_s > 0.0 && std::isfinite(max_speed_deg_s)) || !(acceleration_deg_s2 > 0.0 && std::isfinite(acceleration_deg_s2)))
        throw DeviceFault("turntable speed and acceleration must be positive, got " + std::to_string(max_speed_deg_s)
                          + " deg/s and " + std::to_string(acceleration_deg_s2) + " deg/s^2");
    config_.max_speed_deg_s = max_speed_deg_s;
    config_.acceleration_deg_s2 = acceleration_deg_s2;
}

TurntablePosition TableMotion::velocityDegS(double time_s) const
{
    return {rotation_.velocityDegS(time_s), tilt_.velocityDegS(time_s)};
}

double TableMotion::motionEndS() const
{
    return std::max(rotation_.endTimeS(), tilt_.endTimeS());
}

bool TableMotion::isMoving(double now_s) const
{
    return rotation_.isMoving(now_s) || tilt_.isMoving(now_s);
}

bool TableMotion::settled(double now_s) const
{
    if (isMoving(now_s))
        return false;
    const double amplitude = config_.settle_amplitude_arcsec;
    if (amplitude <= kSettledArcsec || motionEndS() <= 0.0)
        return true;
    const double settle_s = config_.settle_time_constant_s * std::log(amplitude / kSettledArcsec);
    return now_s - motionEndS() >= settle_s;
}

TurntablePosition TableMotion::actualPosition(double time_s, std::mt19937_64 &rng) const
{
    TurntablePosition p{rotation_.positionDeg(time_s), tilt_.positionDeg(time_s)};
    auto ringing_deg = [&](const AxisMotion &axis) {
        const double since_end_s = time_s - axis.endTimeS();
        if (axis.endTimeS() <= 0.0 || since_end_s < 0.0 || since_end_s > 10.0 * config_.settle_time_constant_s)
            return 0.0;
        return config_.settle_amplitude_arcsec / 3600.0 * std::exp(-since_end_s / config_.settle_time_constant_s)
               * std::cos(2.0 * std::numbers::pi * config_.settle_frequency_hz * since_end_s);
    };
    std::normal_distribution<double> jitter(0.0, config_.jitter_rms_arcsec / 3600.0);
    p.rotation_deg += ringing_deg(rotation_) + wander_.rotationOffsetDeg(time_s) + jitter(rng);
    p.tilt_deg += ringing_deg(tilt_) + wander_.tiltOffsetDeg(time_s) + jitter(rng);
    return p;
}

TurntableStatus TableMotion::status(double now_s, std::mt19937_64 &rng)
{
    advanceTo(now_s);
    TurntableStatus s;
    s.position = actualPosition(now_s, rng);
    s.moving = isMoving(now_s);
    s.in_position = !s.moving && !faulted_;
    s.settled = s.in_position && settled(now_s);
    s.homed = homed_;
    s.faulted = faulted_;
    s.fault_text = fault_text_;
    s.fault_class = fault_class_;
    return s;
}

} // namespace starbench::hal::sim
