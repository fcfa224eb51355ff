#include "hal/modbus/modbus_environment_monitor.h"

#include "hal/modbus/device_io.h"

#include <stdexcept>
#include <string>

namespace starbench::hal::modbus {

ModbusEnvironmentMonitor::ModbusEnvironmentMonitor(const LinkConfig &link, RegisterMap map, std::shared_ptr<Clock> clock)
    : map_(std::move(map)), clock_(std::move(clock))
{
    if (map_.device != "environment_monitor")
        throw std::invalid_argument(map_.source + ": an environment monitor needs an environment_monitor register map, "
                                    "got device \"" + map_.device + "\"");
    if (!clock_)
        throw std::invalid_argument("an environment monitor needs the bench clock to time its readings");
    ReadPlan plan;
    for (const char *q : {"temperature", "relative_humidity", "pressure"})
        plan.add(map_.quantity(q));
    poll_blocks_ = plan.blocks();
    link_ = std::make_unique<ModbusLink>(link, "environment monitor " + map_.model);
    link_->open([this](ModbusTransport &t) { poll(t); });
}

ModbusEnvironmentMonitor::~ModbusEnvironmentMonitor() { link_->close(); }

void ModbusEnvironmentMonitor::poll(ModbusTransport &transport)
{
    const RegisterImage image = readBlocks(transport, poll_blocks_);
    const EnvironmentReading r{image.quantity(map_.quantity("temperature")),
                               image.quantity(map_.quantity("relative_humidity")),
                               image.quantity(map_.quantity("pressure")), clock_->nowS()};
    std::lock_guard lock(mutex_);
    cache_ = r;
    read_at_ = std::chrono::steady_clock::now();
}

EnvironmentReading ModbusEnvironmentMonitor::read()
{
    std::lock_guard lock(mutex_);
    checkReadingUsable(*link_, read_at_);
    return cache_;
}

void ModbusEnvironmentMonitor::setSetpointC(double setpoint_c)
{
    throw DeviceFault("environment monitor " + map_.model + " (" + map_.source + "): cannot take the setpoint "
                      + std::to_string(setpoint_c) + " C, its register map has no setpoint register");
}

} // namespace starbench::hal::modbus
