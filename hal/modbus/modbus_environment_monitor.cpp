#include "hal/modbus/modbus_environment_monitor.h"

#include "hal/modbus/device_io.h"

#include <cmath>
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
    setpoint_ = map_.findQuantity("setpoint");
    if (setpoint_)
        plan.add(*setpoint_);
    sensor_temperature_ = map_.findQuantity("sensor_temperature");
    if (sensor_temperature_)
        plan.add(*sensor_temperature_);
    poll_blocks_ = plan.blocks();
    link_ = std::make_unique<ModbusLink>(link, "environment monitor " + map_.model);
    link_->open([this](ModbusTransport &t) { poll(t); });
}

ModbusEnvironmentMonitor::~ModbusEnvironmentMonitor() { link_->close(); }

void ModbusEnvironmentMonitor::poll(ModbusTransport &transport)
{
    const RegisterImage image = readBlocks(transport, poll_blocks_);
    EnvironmentReading r{image.quantity(map_.quantity("temperature")),
                         image.quantity(map_.quantity("relative_humidity")),
                         image.quantity(map_.quantity("pressure")), clock_->nowS()};
    if (sensor_temperature_)
        r.sensor_temperature_c = image.quantity(*sensor_temperature_);
    std::lock_guard lock(mutex_);
    cache_ = r;
    if (setpoint_)
        setpoint_c_ = image.quantity(*setpoint_);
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
    if (setpoint_) {
        const std::string what = "set the setpoint to " + std::to_string(setpoint_c) + " C";
        if ((setpoint_->min_value && setpoint_c < *setpoint_->min_value)
            || (setpoint_->max_value && setpoint_c > *setpoint_->max_value) || !std::isfinite(setpoint_c))
            throw DeviceFault(link_->describe() + ": cannot " + what + ": outside the chamber's range "
                              + std::to_string(setpoint_->min_value.value_or(-INFINITY)) + " .. "
                              + std::to_string(setpoint_->max_value.value_or(INFINITY)) + " C (" + map_.source + ")");
        const EncodedWrite w = encodeForDevice(link_->describe(), *setpoint_, setpoint_c);
        link_->execute(what, [this, what, w](ModbusTransport &t) {
            refusable(t, link_->describe(), what, map_, [&] { writeHolding(t, {w}); });
        });
        std::lock_guard lock(mutex_);
        setpoint_c_ = setpoint_c;
        return;
    }
    throw DeviceFault("environment monitor " + map_.model + " (" + map_.source + "): cannot take the setpoint "
                      + std::to_string(setpoint_c) + " C, its register map has no setpoint register");
}

std::optional<double> ModbusEnvironmentMonitor::setpointC() const
{
    std::lock_guard lock(mutex_);
    return setpoint_c_;
}

std::optional<ChamberRange> ModbusEnvironmentMonitor::chamberRange() const
{
    if (!setpoint_ || !setpoint_->min_value || !setpoint_->max_value)
        return std::nullopt;
    return ChamberRange{*setpoint_->min_value, *setpoint_->max_value, std::nullopt};
}

} // namespace starbench::hal::modbus
