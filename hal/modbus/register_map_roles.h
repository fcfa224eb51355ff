#pragma once

#include "hal/modbus/register_map.h"

#include <string>
#include <string_view>
#include <vector>

namespace starbench::hal::modbus {

// What a register map of one device kind must (or may) contain: the roles the backend
// of that kind reads and writes, with the table kind and unit each role needs.
struct QuantityRole {
    std::string name;
    bool required;
    bool writable;     // must sit in holding registers
    std::string unit;  // the HAL's unit for it ("" for plain counts and codes)
};

struct BitRole {
    std::string name;
    bool required;
    bool writable;  // must be a coil
};

struct CommandRole {
    std::string name;
    bool required;
};

struct DeviceRoles {
    std::string device;
    std::vector<QuantityRole> quantities;
    std::vector<BitRole> status;
    std::vector<CommandRole> commands;
    std::vector<QuantityRole> catalogue_fields;  // empty: the kind has no catalogue
};

// The roles of "turntable", "star_simulator" or "environment_monitor"; nullptr otherwise.
const DeviceRoles *rolesFor(std::string_view device);
// "turntable, star_simulator, environment_monitor"
std::string knownDevices();

// Checks a parsed map against the roles of its device kind: no entry the kind does not
// know, every required role present, written roles in writable tables, the HAL's units.
// Throws std::invalid_argument "<source>: <field>: <why>".
void checkRoles(const RegisterMap &map);

} // namespace starbench::hal::modbus
