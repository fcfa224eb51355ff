#include "hal/modbus/register_map.h"

#include <algorithm>
#include <stdexcept>

namespace starbench::hal::modbus {

bool isBitTable(Table table) { return table == Table::Coil || table == Table::DiscreteInput; }

std::string tableName(Table table)
{
    const std::optional<std::string_view> name = kTableNames.findName(table);
    return name ? std::string(*name) : "?";
}

int registerCount(ValueType type) { return type == ValueType::U16 || type == ValueType::S16 ? 1 : 2; }

std::string typeName(ValueType type)
{
    const std::optional<std::string_view> name = kValueTypeNames.findName(type);
    return name ? std::string(*name) : "?";
}

namespace {
template <class T>
const T &need(const std::map<std::string, T> &entries, const std::string &name, const RegisterMap &map,
              const char *section)
{
    const auto it = entries.find(name);
    if (it == entries.end())
        throw std::invalid_argument(map.source + ": " + section + "." + name + ": not in the register map");
    return it->second;
}

template <class T>
const T *find(const std::map<std::string, T> &entries, const std::string &name)
{
    const auto it = entries.find(name);
    return it == entries.end() ? nullptr : &it->second;
}
} // namespace

const Quantity &RegisterMap::quantity(const std::string &name) const { return need(quantities, name, *this, "quantities"); }
const BitRef &RegisterMap::statusBit(const std::string &name) const { return need(status, name, *this, "status"); }
const CommandRef &RegisterMap::command(const std::string &name) const { return need(commands, name, *this, "commands"); }
const Quantity *RegisterMap::findQuantity(const std::string &name) const { return find(quantities, name); }
const BitRef *RegisterMap::findStatusBit(const std::string &name) const { return find(status, name); }
const CommandRef *RegisterMap::findCommand(const std::string &name) const { return find(commands, name); }

std::string RegisterMap::faultText(int code) const
{
    const auto it = fault_codes.find(code);
    return it != fault_codes.end() ? it->second.text : "fault code " + std::to_string(code);
}

FaultClass RegisterMap::faultClass(int code) const
{
    const auto it = fault_codes.find(code);
    return it != fault_codes.end() ? it->second.fault_class : FaultClass::Operator;
}

int RegisterMap::tableSize(Table table) const
{
    int size = 0;
    for (const auto &[name, q] : quantities)
        if (q.table == table)
            size = std::max(size, q.address + q.registers());
    for (const auto &[name, b] : status)
        if (b.table == table)
            size = std::max(size, b.address + 1);
    for (const auto &[name, c] : commands)
        if (c.table == table)
            size = std::max(size, c.address + 1);
    if (catalogue && catalogue->table == table)
        size = std::max(size, catalogue->address + catalogue->stride * catalogue->max_count);
    return size;
}

} // namespace starbench::hal::modbus
