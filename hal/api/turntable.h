#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace starbench::hal {

enum class TurntableAxis { Rotation, Tilt };

// Turntable angles in degrees. Rotation turns about the sensor's Y axis, tilt about its X.
struct TurntablePosition {
    double rotation_deg = 0.0;
    double tilt_deg = 0.0;
};

struct TurntableLimits {
    double rotation_min_deg = -30.0;
    double rotation_max_deg = 30.0;
    double tilt_min_deg = -30.0;
    double tilt_max_deg = 30.0;

    bool contains(const TurntablePosition &p) const
    {
        return p.rotation_deg >= rotation_min_deg && p.rotation_deg <= rotation_max_deg
               && p.tilt_deg >= tilt_min_deg && p.tilt_deg <= tilt_max_deg;
    }
};

// Who may clear a latched fault. Software (a run's retry) may clear only a Transient one;
// an emergency stop, a limit switch or a following error is cleared only by a person.
enum class FaultClass {
    None,          // not faulted
    Transient,     // the device marks it as safe to clear and retry (a stall, a controller hiccup)
    Operator,      // a person must clear it; also every fault the device does not class
    Unresponsive,  // the controller stopped updating (no heartbeat): it clears when it answers again
};

struct TurntableStatus {
    TurntablePosition position;  // as read back from the encoders
    bool moving = false;         // a motion profile is running
    bool in_position = false;    // the profile has ended at its target, no fault
    bool settled = false;        // in position and the end-of-move ringing has died down
    bool homed = false;          // a home() has completed since the device opened
    bool faulted = false;
    std::string fault_text;      // empty unless faulted
    FaultClass fault_class = FaultClass::None;  // set whenever faulted
    // Only a Transient fault may be cleared by software policy.
    bool softwareMayClear() const { return faulted && fault_class == FaultClass::Transient; }
    // An Operator fault, or one the device does not class: only a person may clear it.
    // (An Unresponsive table is a lost device, handled as such, not a fault to clear.)
    bool needsAPerson() const
    {
        return faulted && fault_class != FaultClass::Transient && fault_class != FaultClass::Unresponsive;
    }
};

// "none", "transient", "operator", "unresponsive".
inline std::string faultClassName(FaultClass fault_class)
{
    switch (fault_class) {
    case FaultClass::None:
        return "none";
    case FaultClass::Transient:
        return "transient";
    case FaultClass::Operator:
        return "operator";
    case FaultClass::Unresponsive:
        return "unresponsive";
    }
    return "operator";
}

// A two-axis turntable. Moves are asynchronous: moveTo/jog return at once and the
// position follows the motion profile. Every method throws DeviceFault when the device
// cannot answer (no response, link lost), status() included. Threading: every method may
// be called from any thread; implementations serialise access internally.
class Turntable {
public:
    virtual ~Turntable() = default;

    // Throws DeviceFault when the target is outside the soft limits or the table is faulted.
    virtual void moveTo(const TurntablePosition &target) = 0;
    // A move relative to the current target of one axis; same checks as moveTo.
    virtual void jog(TurntableAxis axis, double delta_deg) = 0;
    // Decelerates both axes and holds where the motion really ends.
    virtual void stop() = 0;
    // Halts at once and latches a fault (class Operator) until clearFault().
    virtual void emergencyStop() = 0;
    // A person's explicit clear (the window's Clear fault, `run --resume --clear-faults`),
    // or a run's retry after a Transient fault; nothing else calls it.
    virtual void clearFault() = 0;
    // Moves to the reference position (0, 0) and marks the table homed when it gets there.
    virtual void home() = 0;
    // Speed and acceleration of later moves, per axis. Throws DeviceFault if not positive.
    virtual void setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2) = 0;

    virtual TurntableStatus status() const = 0;
    virtual TurntableLimits limits() const = 0;
    // Blocks until the current move has ended (on a simulated virtual clock: advances it).
    // Returns false on timeout.
    virtual bool waitUntilStopped(std::chrono::milliseconds timeout) = 0;
    // The position the controller latched on the star sensor's exposure trigger nearest
    // `exposure_mid_s` (bench clock), if its trigger input is wired to the sensor and it
    // latched one within `tolerance_s`; nullopt otherwise. A latched position sees the
    // table's jitter at the exposure, which readbacks taken between exposures cannot.
    virtual std::optional<TurntablePosition> latchedPosition(double exposure_mid_s, double tolerance_s) const
    {
        (void)exposure_mid_s;
        (void)tolerance_s;
        return std::nullopt;
    }
};

} // namespace starbench::hal
