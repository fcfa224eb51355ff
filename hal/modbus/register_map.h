#pragma once

#include "hal/api/turntable.h"
#include "hal/modbus/register_codec.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

class QJsonValue;

namespace starbench::hal::modbus {

// The four Modbus data tables.
enum class Table {
    Coil,           // read/write bits (function codes 1, 5, 15)
    DiscreteInput,  // read-only bits (2)
    Holding,        // read/write 16-bit registers (3, 6, 16)
    Input,          // read-only 16-bit registers (4)
};
inline constexpr json::EnumNames<Table, 4> kTableNames{{{
    {Table::Coil, "coil"},
    {Table::DiscreteInput, "discrete_input"},
    {Table::Holding, "holding"},
    {Table::Input, "input"},
}}};
bool isBitTable(Table table);
std::string tableName(Table table);  // kTableNames; "?" for a value outside the enum

enum class ValueType { U16, S16, U32, S32, Float32 };
inline constexpr json::EnumNames<ValueType, 5> kValueTypeNames{{{
    {ValueType::U16, "u16"},
    {ValueType::S16, "s16"},
    {ValueType::U32, "u32"},
    {ValueType::S32, "s32"},
    {ValueType::Float32, "float32"},
}}};
int registerCount(ValueType type);  // 1 or 2
std::string typeName(ValueType type);  // kValueTypeNames; "?" outside the enum

// The classes a register map's fault code may name: who may clear it.
inline constexpr json::EnumNames<FaultClass, 2> kFaultClassNames{{{
    {FaultClass::Transient, "transient"},
    {FaultClass::Operator, "operator"},
}}};

// A number carried by one or two registers: engineering value = raw * scale + offset,
// in `unit` (the unit the HAL uses for that quantity: deg, deg/s, degC, hPa, ...).
struct Quantity {
    std::string name;
    Table table = Table::Input;
    int address = 0;
    ValueType type = ValueType::U16;
    WordOrder word_order = WordOrder::ABCD;
    LinearScale scale;
    std::string unit;
    std::optional<double> min_value;       // engineering limits a write must respect
    std::optional<double> max_value;
    std::map<std::string, int> values;     // named raw values of an enumerated quantity
    int registers() const { return registerCount(type); }
};

// A status bit: a coil or discrete input (bit < 0), or bit 0..15 of a register; read
// inverted when the device sets it to 0 for the condition ("not in position"), and OR-ed
// with further bits when a vendor spreads the condition over several (moving: one bit
// per axis).
struct BitRef {
    std::string name;
    Table table = Table::DiscreteInput;
    int address = 0;
    int bit = -1;
    bool inverted = false;
    std::vector<BitRef> any_of;  // further bits: the condition holds when any of them does
};

// A command: writing 1 to a coil, or writing `value` to a holding register. A device with
// a command handshake clears the register (or writes an acknowledge value) once it has
// taken the command: the backend then waits until the register reads `done_value`, so
// that a second command is not written over a first one the device has not taken yet.
struct CommandRef {
    std::string name;
    Table table = Table::Coil;
    int address = 0;
    std::uint16_t value = 1;
    std::optional<std::uint16_t> done_value;  // holding commands only
    int handshake_timeout_ms = 1000;
};

// Soft limits written as data: in a map, for a device without limit registers; in a bench
// file, the travel of that bench (its cabling, its fixtures).
struct StaticLimits {
    double rotation_min_deg = 0.0;
    double rotation_max_deg = 0.0;
    double tilt_min_deg = 0.0;
    double tilt_max_deg = 0.0;
};

// An array of records in consecutive registers (the star simulator's catalogue):
// record i starts at `address + i * stride`; each field is a quantity at its offset.
struct RecordArray {
    Table table = Table::Input;
    int address = 0;
    int stride = 0;
    int max_count = 0;
    std::map<std::string, Quantity> fields;  // field addresses relative to the record
};

// A device fault code: its text, and who may clear it (a code the map does not class is
// an Operator fault: only a person clears it).
struct FaultCode {
    std::string text;
    FaultClass fault_class = FaultClass::Operator;
};

// Which registers of one instrument model carry each quantity, status bit and command,
// and the texts of its fault codes. Loaded from resources/registermaps/*.json
// (docs/MODBUS.md describes the format).
struct RegisterMap {
    std::string model;        // e.g. "turntable-sim"
    std::string device;       // "turntable", "star_simulator" or "environment_monitor"
    std::string description;
    std::string source;       // where it was read from, for messages
    WordOrder word_order = WordOrder::ABCD;
    std::map<std::string, Quantity> quantities;
    std::map<std::string, BitRef> status;
    std::map<std::string, CommandRef> commands;
    std::map<int, FaultCode> fault_codes;
    std::optional<RecordArray> catalogue;
    std::optional<StaticLimits> limits;  // a turntable without limit registers

    // Throw std::invalid_argument naming the map and the missing entry.
    const Quantity &quantity(const std::string &name) const;
    const BitRef &statusBit(const std::string &name) const;
    const CommandRef &command(const std::string &name) const;
    const Quantity *findQuantity(const std::string &name) const;
    const BitRef *findStatusBit(const std::string &name) const;
    const CommandRef *findCommand(const std::string &name) const;
    // The fault code's text, or "fault code N" for a code the map does not list.
    std::string faultText(int code) const;
    // The fault code's class; Operator for a code the map does not list.
    FaultClass faultClass(int code) const;
    // How many coils, discrete inputs, holding and input registers the map spans
    // (one past the highest address used in each table).
    int tableSize(Table table) const;
};

// Parses a register map. Throws std::invalid_argument whose message starts with `source`
// and names the field: "turntable-sim.json: quantities.rotation_position.type: unknown
// type \"f64\"". Checks the JSON, each entry, overlaps within a table, and that every
// role the device kind needs is present with a usable table.
RegisterMap parseRegisterMap(const std::string &json, const std::string &source);

// Reads {"rotation_min_deg", "rotation_max_deg", "tilt_min_deg", "tilt_max_deg"} (all four,
// finite, each minimum below its maximum; "description" allowed), as a map's "limits" or a
// bench file's. Throws std::invalid_argument "<source>: <path>.<key>: <why>".
StaticLimits parseStaticLimits(const QJsonValue &value, const std::string &source, const std::string &path);

} // namespace starbench::hal::modbus
