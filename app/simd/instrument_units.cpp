#include "app/simd/sim_units.h"

#include "hal/api/device_fault.h"

#include <cmath>

namespace starbench::simd {

using hal::modbus::kIllegalDataAddress;
using hal::modbus::kIllegalDataValue;
using hal::modbus::kServerDeviceFailure;
using hal::modbus::Quantity;
using hal::modbus::Table;
using hal::modbus::WriteRequest;

StarSimulatorUnit::StarSimulatorUnit(const hal::modbus::RegisterMap &map, SimdWorld &world) : SimUnit(map, world)
{
    reset();
}

void StarSimulatorUnit::reset()
{
    if (!map_.catalogue)
        return;
    const std::vector<hal::CatalogueStar> stars = world_.world().catalogue();
    const hal::modbus::RecordArray &records = *map_.catalogue;
    const int count = std::min(static_cast<int>(stars.size()), records.max_count);
    bank_.setQuantity(map_.quantity("catalogue_count"), count);
    for (int i = 0; i < count; ++i) {
        const hal::CatalogueStar &star = stars[static_cast<std::size_t>(i)];
        for (const auto &[name, field] : records.fields) {
            Quantity q = field;
            q.address += records.address + i * records.stride;
            const double value = name == "id" ? star.id : name == "x" ? star.x : name == "y" ? star.y
                                                        : name == "z" ? star.z : star.magnitude;
            bank_.setQuantity(q, value);
        }
    }
}

int StarSimulatorUnit::refresh()
{
    hal::sim::SimWorld &w = world_.world();
    const Quantity &mode = map_.quantity("mode");
    const bool pattern = w.starSimulatorMode() == hal::StarSimulatorMode::StaticPattern;
    bank_.setQuantity(mode, mode.values.at(pattern ? "static_pattern" : "single_star"));
    bank_.setQuantity(map_.quantity("magnitude"), w.starMagnitude());
    bank_.setStatusBit(map_.statusBit("star_on"), w.starOn());
    const bool lamp_failure = w.faults().lamp_failure;
    if (const auto *b = map_.findStatusBit("lamp_failure"))
        bank_.setStatusBit(*b, lamp_failure);
    if (const Quantity *code = map_.findQuantity("fault_code"))
        bank_.setQuantity(*code, lamp_failure ? 1 : 0);
    return 0;
}

int StarSimulatorUnit::write(const WriteRequest &request)
{
    hal::sim::SimWorld &w = world_.world();
    if (request.table == Table::Coil) {
        const auto &star_on = map_.statusBit("star_on");
        if (request.values.size() != 1 || request.address != star_on.address)
            return kIllegalDataAddress;
        try {
            w.setStarOn(request.values[0] != 0);
        } catch (const hal::DeviceFault &) {
            return kServerDeviceFailure;  // the lamp has failed
        }
        return 0;
    }
    if (!writesOnlyQuantities(request))
        return kIllegalDataAddress;
    const std::vector<std::uint16_t> old = store(request);
    try {
        if (touches(request, "mode")) {
            const Quantity &mode = map_.quantity("mode");
            const auto raw = static_cast<int>(std::lround(bank_.quantity(mode)));
            if (raw != mode.values.at("single_star") && raw != mode.values.at("static_pattern")) {
                restore(request, old);
                return kIllegalDataValue;
            }
            w.setStarSimulatorMode(raw == mode.values.at("static_pattern") ? hal::StarSimulatorMode::StaticPattern
                                                                           : hal::StarSimulatorMode::SingleStar);
        }
        if (touches(request, "magnitude"))
            w.setStarMagnitude(bank_.quantity(map_.quantity("magnitude")));
    } catch (const hal::DeviceFault &) {
        restore(request, old);
        return kIllegalDataValue;
    }
    return 0;
}

int EnvironmentUnit::refresh()
{
    const hal::EnvironmentReading r = world_.world().environment();
    try {
        bank_.setQuantity(map_.quantity("temperature"), r.temperature_c);
        bank_.setQuantity(map_.quantity("relative_humidity"), r.relative_humidity_pct);
        bank_.setQuantity(map_.quantity("pressure"), r.pressure_hpa);
        if (const Quantity *sensor = map_.findQuantity("sensor_temperature"))
            bank_.setQuantity(*sensor, world_.world().sensorTemperatureC());
        if (const Quantity *setpoint = map_.findQuantity("setpoint"))
            if (const std::optional<double> setpoint_c = world_.world().chamberSetpointC())
                bank_.setQuantity(*setpoint, *setpoint_c);
    } catch (const std::invalid_argument &) {
        return kServerDeviceFailure;  // a reading the registers cannot carry
    }
    return 0;
}

// The chamber's setpoint, where the map has one; a value outside the chamber's range is
// refused as the device would, and the register keeps its old value.
int EnvironmentUnit::write(const WriteRequest &request)
{
    if (request.table == Table::Coil || !map_.findQuantity("setpoint") || !writesOnlyQuantities(request))
        return kIllegalDataAddress;
    const std::vector<std::uint16_t> old = store(request);
    try {
        world_.world().setChamberSetpointC(bank_.quantity(map_.quantity("setpoint")));
    } catch (const hal::DeviceFault &) {
        restore(request, old);
        return kIllegalDataValue;
    }
    return 0;
}

} // namespace starbench::simd
