#include "hal/modbus/register_map_roles.h"

#include "core/json/json_error.h"
#include <stdexcept>

namespace starbench::hal::modbus {
namespace {

const std::vector<DeviceRoles> &allRoles()
{
    static const std::vector<DeviceRoles> roles = {
        {"turntable",
         {
             {"rotation_position", true, false, "deg"},
             {"tilt_position", true, false, "deg"},
             {"rotation_target", true, true, "deg"},
             {"tilt_target", true, true, "deg"},
             {"max_speed", false, true, "deg/s"},
             {"rotation_max_speed", false, true, "deg/s"},
             {"tilt_max_speed", false, true, "deg/s"},
             {"acceleration", false, true, "deg/s^2"},
             {"rotation_min", false, false, "deg"},
             {"rotation_max", false, false, "deg"},
             {"tilt_min", false, false, "deg"},
             {"tilt_max", false, false, "deg"},
             {"jog_delta", false, true, "deg"},
             {"fault_code", false, false, ""},
             {"heartbeat", false, false, "s"},
         },
         {
             {"moving", true, false},
             {"in_position", true, false},
             {"faulted", true, false},
             {"settled", false, false},
             {"homed", false, false},
             {"emergency_stop", false, false},
         },
         {
             {"move", true},
             {"stop", true},
             {"emergency_stop", true},
             {"home", true},
             {"clear_fault", true},
             {"jog_rotation", false},
             {"jog_tilt", false},
         },
         {}},
        {"star_simulator",
         {
             {"mode", true, true, ""},
             {"magnitude", true, true, "mag"},
             {"fault_code", false, false, ""},
             {"catalogue_count", false, false, ""},
         },
         {
             {"star_on", true, true},
             {"lamp_failure", false, false},
         },
         {},
         {
             {"id", false, false, ""},
             {"x", true, false, ""},
             {"y", true, false, ""},
             {"z", true, false, ""},
             {"magnitude", true, false, "mag"},
         }},
        {"environment_monitor",
         {
             {"temperature", true, false, "degC"},
             {"relative_humidity", true, false, "%RH"},
             {"pressure", true, false, "hPa"},
             // A thermal chamber's: the setpoint it is given (its min and max the
             // chamber's range) and the temperature of the sensor inside it.
             {"setpoint", false, true, "degC"},
             {"sensor_temperature", false, false, "degC"},
         },
         {},
         {},
         {}},
    };
    return roles;
}

struct Failer {
    std::string source;
    [[noreturn]] void fail(const std::string &path, const std::string &expected, const std::string &got) const
    {
        throw json::JsonFieldError(source, path, expected, got);
    }
};

} // namespace

const DeviceRoles *rolesFor(std::string_view device)
{
    for (const DeviceRoles &r : allRoles())
        if (r.device == device)
            return &r;
    return nullptr;
}

std::string knownDevices()
{
    std::string text;
    for (const DeviceRoles &r : allRoles())
        text += (text.empty() ? "" : ", ") + r.device;
    return text;
}

void checkRoles(const RegisterMap &m)
{
    const Failer p{m.source};
    const DeviceRoles *roles = rolesFor(m.device);
    if (!roles)
        p.fail("device", "one of " + knownDevices(), "\"" + m.device + "\"");
    const std::string kind = "a " + m.device + " map";
    auto names = [](const auto &list) {
        std::string text;
        for (const auto &r : list)
            text += (text.empty() ? "" : ", ") + r.name;
        return text;
    };
    auto checkQuantity = [&](const QuantityRole *role, const Quantity *q, const std::string &path) {
        if (!q) {
            if (role->required)
                p.fail(path, "an entry (" + kind + " needs it)", "nothing");
            return;
        }
        if (role->writable && q->table != Table::Holding)
            p.fail(path + ".table", "\"holding\" (the backend writes it)", "\"" + tableName(q->table) + "\"");
        if (!role->unit.empty() && q->unit != role->unit)
            p.fail(path + ".unit", "\"" + role->unit + "\" (convert with scale and offset)", "\"" + q->unit + "\"");
    };
    auto findRole = [](const auto &list, const std::string &name) -> decltype(&list.front()) {
        for (const auto &r : list)
            if (r.name == name)
                return &r;
        return nullptr;
    };

    for (const auto &[name, q] : m.quantities)
        if (!findRole(roles->quantities, name))
            p.fail("quantities." + name, "a quantity of " + kind + ", one of " + names(roles->quantities),
                   "an unknown quantity");
    for (const QuantityRole &role : roles->quantities)
        checkQuantity(&role, m.findQuantity(role.name), "quantities." + role.name);

    for (const auto &[name, b] : m.status) {
        const BitRole *role = findRole(roles->status, name);
        if (!role)
            p.fail("status." + name, "a status bit of " + kind + ", one of " + names(roles->status),
                   "an unknown status bit");
        if (role->writable && b.table != Table::Coil)
            p.fail("status." + name + ".table", "\"coil\" (the backend writes it)", "\"" + tableName(b.table) + "\"");
        if (role->writable && (b.inverted || !b.any_of.empty()))
            p.fail("status." + name, "one coil, not inverted (the backend writes it)",
                   b.inverted ? "an inverted bit" : "several bits");
    }
    for (const BitRole &role : roles->status)
        if (role.required && !m.findStatusBit(role.name))
            p.fail("status." + role.name, "a status bit (" + kind + " needs it)", "nothing");

    for (const auto &[name, c] : m.commands)
        if (!findRole(roles->commands, name))
            p.fail("commands." + name, "a command of " + kind + ", one of " + names(roles->commands),
                   "an unknown command");
    for (const CommandRole &role : roles->commands)
        if (role.required && !m.findCommand(role.name))
            p.fail("commands." + role.name, "a command (" + kind + " needs it)", "nothing");

    if (m.device == "turntable") {
        const bool one_speed = m.findQuantity("max_speed") != nullptr;
        const bool rotation_speed = m.findQuantity("rotation_max_speed") != nullptr;
        const bool tilt_speed = m.findQuantity("tilt_max_speed") != nullptr;
        if (rotation_speed != tilt_speed)
            p.fail(rotation_speed ? "quantities.tilt_max_speed" : "quantities.rotation_max_speed",
                   "a quantity (per-axis speeds come in pairs: rotation_max_speed and tilt_max_speed)", "nothing");
        if (one_speed == rotation_speed)
            p.fail("quantities.max_speed",
                   one_speed ? "max_speed or the per-axis speeds, not both"
                             : "a quantity (a turntable map needs max_speed, or rotation_max_speed and tilt_max_speed)",
                   one_speed ? "both" : "nothing");
        int limit_registers = 0;
        for (const char *q : {"rotation_min", "rotation_max", "tilt_min", "tilt_max"})
            limit_registers += m.findQuantity(q) ? 1 : 0;
        if (limit_registers != 0 && limit_registers != 4)
            p.fail("quantities.rotation_min",
                   "the limit registers as a set: rotation_min, rotation_max, tilt_min and tilt_max",
                   std::to_string(limit_registers) + " of them");
        if (limit_registers == 4 && m.limits)
            p.fail("limits", "the limits in registers or here, not both (the map has limit registers)", "both");
        const bool jog_r = m.findCommand("jog_rotation") != nullptr;
        const bool jog_t = m.findCommand("jog_tilt") != nullptr;
        if (jog_r != jog_t)
            p.fail(jog_r ? "commands.jog_tilt" : "commands.jog_rotation",
                   "a command (jog commands come in pairs: jog_rotation and jog_tilt)", "nothing");
        if (jog_r && !m.findQuantity("jog_delta"))
            p.fail("quantities.jog_delta", "a quantity (the jog commands need it)", "nothing");
    }
    if (m.device == "star_simulator") {
        const Quantity &mode = m.quantity("mode");
        for (const char *v : {"single_star", "static_pattern"})
            if (!mode.values.count(v))
                p.fail("quantities.mode.values." + std::string(v), "a raw value (the mode needs one for it)", "nothing");
    }
    if (m.catalogue) {
        if (roles->catalogue_fields.empty())
            p.fail("catalogue", "no catalogue (" + kind + " has none)", "a catalogue");
        if (!m.findQuantity("catalogue_count"))
            p.fail("quantities.catalogue_count", "a quantity (the catalogue needs it)", "nothing");
        for (const auto &[name, f] : m.catalogue->fields)
            if (!findRole(roles->catalogue_fields, name))
                p.fail("catalogue.fields." + name, "a catalogue field, one of " + names(roles->catalogue_fields),
                       "an unknown field");
        for (const QuantityRole &role : roles->catalogue_fields) {
            const auto it = m.catalogue->fields.find(role.name);
            checkQuantity(&role, it == m.catalogue->fields.end() ? nullptr : &it->second, "catalogue.fields." + role.name);
        }
    }
}

} // namespace starbench::hal::modbus
