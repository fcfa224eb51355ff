#pragma once

#include "hal/api/turntable.h"
#include "hal/modbus/link_config.h"
#include "hal/modbus/modbus_link.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

namespace starbench::hal::modbus {

// A two-axis turntable behind a Modbus register map (device "turntable"). Its link's
// I/O thread polls position and status into a cache; status() answers from the cache
// (throwing when the link is lost, the device refused the poll or the reading is stale)
// and never waits on the network. Commands go through the I/O thread and wait for the
// device's acknowledgement. A link lost while the table was moving latches a fault
// ("link lost during a move") until clearFault(); a heartbeat register that stops
// changing reads as a fault. Jogs are never retried, since a repeated one would move twice.
//
// Threading: every method may be called from any thread.
class ModbusTurntable final : public Turntable {
public:
    // The soft limits of the bench the table is mounted on (its cabling, its fixtures),
    // from the bench file: they may only narrow what the device allows. `source` and `path`
    // name them in messages ("bench.json", "devices.turntable.limits").
    struct BenchLimits {
        StaticLimits limits;
        std::string source;
        std::string path;
    };

    // Opens the link, waits for the first poll and reads the soft limits: the device's
    // limit registers, else the map's "limits". Bench limits, when given, must lie within
    // those and then are the limits in force; with neither registers nor map limits they
    // alone are enough. Throws DeviceFault when the device cannot be reached or refuses,
    // std::invalid_argument for a map of another device kind, a table without any soft
    // limits; json::JsonFieldError for a bench limit beyond the device's ("bench.json:
    // devices.turntable.limits.tilt_max_deg: expected a number at most 30 deg, the device's
    // soft limit (read from its limit registers): …, got 30.5 deg").
    ModbusTurntable(const LinkConfig &link, RegisterMap map, std::optional<BenchLimits> bench_limits = std::nullopt);
    ~ModbusTurntable() override;

    void moveTo(const TurntablePosition &target) override;
    void jog(TurntableAxis axis, double delta_deg) override;
    void stop() override;
    void emergencyStop() override;
    void clearFault() override;
    void home() override;
    void setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2) override;
    TurntableStatus status() const override;
    TurntableLimits limits() const override;
    bool waitUntilStopped(std::chrono::milliseconds timeout) override;

    LinkState linkState() const { return link_->state(); }
    LinkHealth linkHealth() const { return link_->health(); }
    // The last status the poll read, as the device reported it, and its age.
    struct Reading {
        TurntableStatus status;
        double age_s = 0.0;
        std::uint64_t sequence = 0;  // counts successful polls
    };
    Reading lastReading() const;

private:
    void poll(ModbusTransport &transport);
    void onLinkChange();
    void command(const std::string &what, const char *name);
    // Under mutex_: the checks of status() that throw.
    void checkAnswerableLocked() const;
    void checkCommandable(const TurntablePosition &target) const;
    // On the I/O thread: the target registers the device steps a jog from.
    TurntablePosition readTarget(ModbusTransport &transport) const;
    // The device's own limits: its limit registers, else the map's; none without either.
    std::optional<TurntableLimits> readDeviceLimits();

    RegisterMap map_;
    std::vector<ReadBlock> poll_blocks_;
    TurntableLimits limits_;
    // The limits in force are the bench's: narrower than what the device itself refuses,
    // so a relative jog is checked here too before it is sent.
    bool bench_limits_in_force_ = false;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    TurntableStatus cache_;
    std::chrono::steady_clock::time_point read_at_{};
    std::uint64_t sequence_ = 0;
    std::optional<double> heartbeat_s_;
    std::chrono::steady_clock::time_point heartbeat_changed_at_{};
    std::string latched_fault_;  // the backend's own fault: a link lost during a move
    bool loss_noted_ = false;
    std::unique_ptr<ModbusLink> link_;  // last: its I/O thread stops before the rest goes
};

} // namespace starbench::hal::modbus
