#pragma once

#include "hal/api/turntable.h"
#include "hal/sim/axis_motion.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/sim_faults.h"
#include "hal/sim/table_wander.h"

#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace starbench::hal::sim {

// The simulated two-axis table: motion profiles per axis, soft limits (a target beyond
// is refused) and hard limits (a move that would pass one stops there with a latched
// fault), the settling transient, jitter and slow wander of the real position, homing,
// and the motion faults (stall, following error, limit hit) that latch part of the way
// through a move. A stall latches as Transient (a retry may clear it); a hard limit, a
// following error and an emergency stop as Operator faults, as a real controller's would. Not thread-safe: SimWorld calls it under its lock, with the time of
// each call.
class TableMotion {
public:
    // `wander_seed` draws the slow wander (TableWander).
    explicit TableMotion(const TurntableConfig &config, std::uint64_t wander_seed = 0);

    // Throw DeviceFault for a faulted table, a non-finite target or one outside the limits.
    void moveTo(const TurntablePosition &target, double now_s, const FaultConfig &faults);
    void jog(TurntableAxis axis, double delta_deg, double now_s, const FaultConfig &faults);
    void home(double now_s, const FaultConfig &faults);
    void stop(double now_s);
    void emergencyStop(double now_s);
    void clearFault(double now_s);
    void setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2);

    TurntableStatus status(double now_s, std::mt19937_64 &rng);
    // The real position at a time: the profile, plus the settling ringing, wander and jitter.
    TurntablePosition actualPosition(double time_s, std::mt19937_64 &rng) const;
    // The profile's angular rates at a time (deg/s), without the settling, wander or jitter.
    TurntablePosition velocityDegS(double time_s) const;
    double motionEndS() const;
    bool isMoving(double now_s) const;
    const TurntableLimits &limits() const { return config_.limits; }

private:
    struct LatchedFault {
        std::string text;
        FaultClass fault_class = FaultClass::Operator;
    };
    struct PendingFault {
        double at_s;
        LatchedFault fault;
    };
    // Brings the state up to `now_s`: latches a fault that is due, completes homing.
    void advanceTo(double now_s);
    void checkCommandable(const TurntablePosition &target) const;
    void plan(const TurntablePosition &target, double now_s, const FaultConfig &faults);
    // Where a move from the current targets towards `target` ends and the fault it
    // latches there, if it would pass a hard limit or a move fault is switched on.
    std::optional<LatchedFault> limitGoal(const TurntablePosition &target, const FaultConfig &faults,
                                          TurntablePosition &goal) const;
    bool settled(double now_s) const;

    TurntableConfig config_;
    TableWander wander_;
    AxisMotion rotation_;
    AxisMotion tilt_;
    bool homed_ = false;
    bool home_pending_ = false;
    bool faulted_ = false;
    std::string fault_text_;
    FaultClass fault_class_ = FaultClass::None;
    std::optional<PendingFault> pending_fault_;
};

} // namespace starbench::hal::sim
