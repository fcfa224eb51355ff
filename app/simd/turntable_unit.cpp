#include "app/simd/sim_units.h"

#include "hal/api/device_fault.h"

#include <cmath>

namespace starbench::simd {

using hal::modbus::kIllegalDataAddress;
using hal::modbus::kIllegalDataValue;
using hal::modbus::kNoReply;
using hal::modbus::kServerDeviceFailure;
using hal::modbus::Quantity;
using hal::modbus::Table;
using hal::modbus::WriteRequest;

bool SimUnit::writesOnlyQuantities(const WriteRequest &request) const
{
    for (std::size_t i = 0; i < request.values.size(); ++i) {
        const int address = request.address + static_cast<int>(i);
        bool covered = false;
        for (const auto &[name, q] : map_.quantities)
            covered = covered || (q.table == Table::Holding && address >= q.address && address < q.address + q.registers());
        if (!covered)
            return false;
    }
    return true;
}

bool SimUnit::touches(const WriteRequest &request, const char *name) const
{
    const Quantity *q = map_.findQuantity(name);
    if (!q || q->table != request.table)
        return false;
    const int end = request.address + static_cast<int>(request.values.size());
    return request.address < q->address + q->registers() && q->address < end;
}

std::vector<std::uint16_t> SimUnit::store(const WriteRequest &request)
{
    std::vector<std::uint16_t> old;
    for (std::size_t i = 0; i < request.values.size(); ++i) {
        const int address = request.address + static_cast<int>(i);
        old.push_back(bank_.word(Table::Holding, address));
        bank_.setWord(Table::Holding, address, request.values[i]);
    }
    return old;
}

void SimUnit::restore(const WriteRequest &request, const std::vector<std::uint16_t> &old_words)
{
    for (std::size_t i = 0; i < old_words.size(); ++i)
        bank_.setWord(Table::Holding, request.address + static_cast<int>(i), old_words[i]);
}

TurntableUnit::TurntableUnit(const hal::modbus::RegisterMap &map, SimdWorld &world) : SimUnit(map, world) { reset(); }

void TurntableUnit::reset()
{
    frozen_ = false;
    const hal::sim::TurntableConfig &c = world_.config().turntable;
    for (const auto &[name, q] : map_.quantities)
        if (q.table == Table::Holding)
            bank_.setQuantity(q, 0.0);
    bank_.setQuantity(map_.quantity("max_speed"), c.max_speed_deg_s);
    bank_.setQuantity(map_.quantity("acceleration"), c.acceleration_deg_s2);
    bank_.setQuantity(map_.quantity("rotation_min"), c.limits.rotation_min_deg);
    bank_.setQuantity(map_.quantity("rotation_max"), c.limits.rotation_max_deg);
    bank_.setQuantity(map_.quantity("tilt_min"), c.limits.tilt_min_deg);
    bank_.setQuantity(map_.quantity("tilt_max"), c.limits.tilt_max_deg);
}

int TurntableUnit::faultCode(const std::string &fault_text) const
{
    for (const auto &[code, fault] : map_.fault_codes)
        if (fault.text == fault_text)
            return code;
    return 255;  // the map's catch-all "controller fault"
}

int TurntableUnit::refresh()
{
    if (frozen_)
        return 0;
    hal::TurntableStatus s;
    try {
        s = world_.world().tableStatus();
    } catch (const hal::DeviceFault &) {
        return kNoReply;  // the simulated link fault: the controller does not answer
    }
    try {
        bank_.setQuantity(map_.quantity("rotation_position"), s.position.rotation_deg);
        bank_.setQuantity(map_.quantity("tilt_position"), s.position.tilt_deg);
    } catch (const std::invalid_argument &) {
        return kServerDeviceFailure;  // an angle the register cannot carry
    }
    bank_.setStatusBit(map_.statusBit("moving"), s.moving);
    bank_.setStatusBit(map_.statusBit("in_position"), s.in_position);
    bank_.setStatusBit(map_.statusBit("faulted"), s.faulted);
    if (const auto *b = map_.findStatusBit("settled"))
        bank_.setStatusBit(*b, s.settled);
    if (const auto *b = map_.findStatusBit("homed"))
        bank_.setStatusBit(*b, s.homed);
    if (const auto *b = map_.findStatusBit("emergency_stop"))
        bank_.setStatusBit(*b, s.faulted && s.fault_text == "emergency stop");
    if (const Quantity *code = map_.findQuantity("fault_code"))
        bank_.setQuantity(*code, s.faulted ? faultCode(s.fault_text) : 0);
    if (const Quantity *beat = map_.findQuantity("heartbeat")) {
        const double ticks = std::floor(world_.world().nowS() / beat->scale.scale);
        bank_.setWord(beat->table, beat->address, static_cast<std::uint16_t>(std::fmod(ticks, 65536.0)));
    }
    for (const auto &[name, c] : map_.commands)
        if (c.table == Table::Coil)
            bank_.setBit(Table::Coil, c.address, false);
    return 0;
}

int TurntableUnit::write(const WriteRequest &request)
{
    if (request.table == Table::Holding) {
        if (!writesOnlyQuantities(request))
            return kIllegalDataAddress;
        const std::vector<std::uint16_t> old = store(request);
        if (!frozen_ && (touches(request, "max_speed") || touches(request, "acceleration"))) {
            try {
                world_.world().setTableMotionProfile(bank_.quantity(map_.quantity("max_speed")),
                                                     bank_.quantity(map_.quantity("acceleration")));
            } catch (const hal::DeviceFault &) {
                restore(request, old);
                return kIllegalDataValue;
            }
        }
        return 0;
    }
    std::vector<std::string> commands;
    for (std::size_t i = 0; i < request.values.size(); ++i) {
        const int coil = request.address + static_cast<int>(i);
        const hal::modbus::CommandRef *found = nullptr;
        for (const auto &[name, c] : map_.commands)
            if (c.table == Table::Coil && c.address == coil)
                found = &c;
        if (!found)
            return kIllegalDataAddress;
        if (request.values[i] != 0)
            commands.push_back(found->name);
    }
    for (const std::string &name : commands)
        if (const int code = runCommand(name); code != 0)
            return code;
    return 0;
}

int TurntableUnit::runCommand(const std::string &name)
{
    if (frozen_)
        return 0;
    hal::sim::SimWorld &w = world_.world();
    bool was_faulted = false;
    try {
        was_faulted = w.tableStatus().faulted;
        if (name == "move")
            w.moveTable({bank_.quantity(map_.quantity("rotation_target")), bank_.quantity(map_.quantity("tilt_target"))});
        else if (name == "stop")
            w.stopTable();
        else if (name == "emergency_stop")
            w.emergencyStopTable();
        else if (name == "home")
            w.homeTable();
        else if (name == "clear_fault")
            w.clearTableFault();
        else if (name == "jog_rotation")
            w.jogTable(hal::TurntableAxis::Rotation, bank_.quantity(map_.quantity("jog_delta")));
        else if (name == "jog_tilt")
            w.jogTable(hal::TurntableAxis::Tilt, bank_.quantity(map_.quantity("jog_delta")));
    } catch (const hal::DeviceFault &) {
        // A refusal, or the simulated link fault (then the status does not answer either).
        try {
            w.tableStatus();
        } catch (const hal::DeviceFault &) {
            return kNoReply;
        }
        return was_faulted ? kServerDeviceFailure : kIllegalDataValue;
    }
    return 0;
}

} // namespace starbench::simd
