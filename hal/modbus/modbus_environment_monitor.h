#pragma once

#include "hal/api/clock.h"
#include "hal/api/environment_monitor.h"
#include "hal/modbus/link_config.h"
#include "hal/modbus/modbus_link.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <chrono>
#include <memory>
#include <mutex>

namespace starbench::hal::modbus {

// The lab's temperature, humidity and pressure sensor behind a Modbus register map
// (device "environment_monitor"), or a thermal chamber when the map has a "setpoint"
// holding register; a "sensor_temperature" quantity (a chamber's probe on the unit) is
// read into EnvironmentReading::sensor_temperature_c. The link's I/O thread polls the
// values (and the setpoint) and stamps each poll with the bench clock; read() hands out
// the latest without waiting.
// Threading: every method may be called from any thread.
class ModbusEnvironmentMonitor final : public EnvironmentMonitor {
public:
    // Opens the link and waits for the first reading. Throws DeviceFault when the device
    // cannot be reached or refuses, std::invalid_argument for a map of another kind.
    ModbusEnvironmentMonitor(const LinkConfig &link, RegisterMap map, std::shared_ptr<Clock> clock);
    ~ModbusEnvironmentMonitor() override;

    // The latest reading; throws DeviceFault when the link is lost or the reading stale.
    EnvironmentReading read() override;
    // A map with a setpoint register takes a setpoint (within its min and max, which are
    // the chamber's range); one without refuses it, naming the map.
    bool hasSetpoint() const override { return setpoint_ != nullptr; }
    void setSetpointC(double setpoint_c) override;
    std::optional<double> setpointC() const override;
    std::optional<ChamberRange> chamberRange() const override;

    LinkState linkState() const { return link_->state(); }
    LinkHealth linkHealth() const { return link_->health(); }

private:
    void poll(ModbusTransport &transport);

    RegisterMap map_;
    std::shared_ptr<Clock> clock_;
    std::vector<ReadBlock> poll_blocks_;
    mutable std::mutex mutex_;
    EnvironmentReading cache_;
    const Quantity *setpoint_ = nullptr;   // in map_; none for a lab sensor
    const Quantity *sensor_temperature_ = nullptr;  // in map_: a chamber's probe on the unit; optional
    std::optional<double> setpoint_c_;     // as last polled or written
    std::chrono::steady_clock::time_point read_at_{};
    std::unique_ptr<ModbusLink> link_;  // last: its I/O thread stops before the rest goes
};

} // namespace starbench::hal::modbus
