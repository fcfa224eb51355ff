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
// (device "environment_monitor"). The link's I/O thread polls the three values and
// stamps each poll with the bench clock; read() hands out the latest without waiting.
// Threading: every method may be called from any thread.
class ModbusEnvironmentMonitor final : public EnvironmentMonitor {
public:
    // Opens the link and waits for the first reading. Throws DeviceFault when the device
    // cannot be reached or refuses, std::invalid_argument for a map of another kind.
    ModbusEnvironmentMonitor(const LinkConfig &link, RegisterMap map, std::shared_ptr<Clock> clock);
    ~ModbusEnvironmentMonitor() override;

    // The latest reading; throws DeviceFault when the link is lost or the reading stale.
    EnvironmentReading read() override;
    // Its register maps read temperature, humidity and pressure only: a setpoint is refused,
    // naming the map.
    void setSetpointC(double setpoint_c) override;

    LinkState linkState() const { return link_->state(); }
    LinkHealth linkHealth() const { return link_->health(); }

private:
    void poll(ModbusTransport &transport);

    RegisterMap map_;
    std::shared_ptr<Clock> clock_;
    std::vector<ReadBlock> poll_blocks_;
    mutable std::mutex mutex_;
    EnvironmentReading cache_;
    std::chrono::steady_clock::time_point read_at_{};
    std::unique_ptr<ModbusLink> link_;  // last: its I/O thread stops before the rest goes
};

} // namespace starbench::hal::modbus
