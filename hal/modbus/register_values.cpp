#include "hal/modbus/register_values.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace starbench::hal::modbus {
namespace {

std::string describe(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

std::pair<double, double> rawRange(ValueType type)
{
    switch (type) {
    case ValueType::U16: return {0.0, 65535.0};
    case ValueType::S16: return {-32768.0, 32767.0};
    case ValueType::U32: return {0.0, 4294967295.0};
    case ValueType::S32: return {-2147483648.0, 2147483647.0};
    case ValueType::Float32: return {-std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
    }
    return {0.0, 0.0};
}

int tableIndex(Table t) { return static_cast<int>(t); }
int bitIndex(Table t) { return t == Table::Coil ? 0 : 1; }
int wordIndex(Table t) { return t == Table::Holding ? 0 : 1; }

} // namespace

std::vector<std::uint16_t> encodeQuantity(const Quantity &q, double value)
{
    if (!std::isfinite(value))
        throw std::invalid_argument(q.name + ": " + describe(value) + " is not a finite value");
    if ((q.min_value && value < *q.min_value) || (q.max_value && value > *q.max_value))
        throw std::invalid_argument(q.name + ": " + describe(value) + " " + q.unit + " is outside "
                                    + describe(q.min_value.value_or(-INFINITY)) + ".."
                                    + describe(q.max_value.value_or(INFINITY)) + " " + q.unit);
    const double raw = q.scale.toRaw(value);
    const auto [lo, hi] = rawRange(q.type);
    const double counts = q.type == ValueType::Float32 ? raw : std::round(raw);
    if (!(counts >= lo && counts <= hi))
        throw std::invalid_argument(q.name + ": " + describe(value) + " " + q.unit + " does not fit a "
                                    + typeName(q.type) + " register at scale " + describe(q.scale.scale));
    switch (q.type) {
    case ValueType::U16: return {static_cast<std::uint16_t>(counts)};
    case ValueType::S16: return {static_cast<std::uint16_t>(static_cast<std::int16_t>(counts))};
    case ValueType::U32: {
        const auto bits = static_cast<std::uint32_t>(counts);
        const RegisterPair r = encodeInt32(static_cast<std::int32_t>(bits), q.word_order);
        return {r[0], r[1]};
    }
    case ValueType::S32: {
        const RegisterPair r = encodeInt32(static_cast<std::int32_t>(counts), q.word_order);
        return {r[0], r[1]};
    }
    case ValueType::Float32: {
        const RegisterPair r = encodeFloat32(static_cast<float>(counts), q.word_order);
        return {r[0], r[1]};
    }
    }
    return {};
}

double decodeQuantity(const Quantity &q, std::span<const std::uint16_t> words)
{
    if (words.size() < static_cast<std::size_t>(q.registers()))
        throw std::invalid_argument(q.name + ": needs " + std::to_string(q.registers()) + " registers");
    double raw = 0.0;
    switch (q.type) {
    case ValueType::U16: raw = words[0]; break;
    case ValueType::S16: raw = static_cast<std::int16_t>(words[0]); break;
    case ValueType::U32: raw = static_cast<std::uint32_t>(decodeInt32({words[0], words[1]}, q.word_order)); break;
    case ValueType::S32: raw = decodeInt32({words[0], words[1]}, q.word_order); break;
    case ValueType::Float32: raw = decodeFloat32({words[0], words[1]}, q.word_order); break;
    }
    return q.scale.toValue(raw);
}

double RegisterView::quantity(const Quantity &q) const
{
    std::array<std::uint16_t, 2> words{};
    for (int i = 0; i < q.registers(); ++i)
        words[static_cast<std::size_t>(i)] = word(q.table, q.address + i);
    return decodeQuantity(q, std::span<const std::uint16_t>(words.data(), static_cast<std::size_t>(q.registers())));
}

bool RegisterView::statusBit(const BitRef &b) const
{
    const bool raw = isBitTable(b.table) ? bit(b.table, b.address) : ((word(b.table, b.address) >> b.bit) & 1u) != 0;
    if (raw != b.inverted)
        return true;
    for (const BitRef &other : b.any_of)
        if (statusBit(other))
            return true;
    return false;
}

void RegisterImage::storeWords(Table table, int first, std::span<const std::uint16_t> words)
{
    auto &t = tables_[static_cast<std::size_t>(tableIndex(table))];
    for (std::size_t i = 0; i < words.size(); ++i)
        t[first + static_cast<int>(i)] = words[i];
}

void RegisterImage::storeBits(Table table, int first, const std::vector<bool> &bits)
{
    auto &t = tables_[static_cast<std::size_t>(tableIndex(table))];
    for (std::size_t i = 0; i < bits.size(); ++i)
        t[first + static_cast<int>(i)] = bits[i] ? 1 : 0;
}

std::uint16_t RegisterImage::word(Table table, int address) const
{
    const auto &t = tables_[static_cast<std::size_t>(tableIndex(table))];
    const auto it = t.find(address);
    if (it == t.end())
        throw std::out_of_range(tableName(table) + " " + std::to_string(address) + " was not read");
    return it->second;
}

bool RegisterImage::bit(Table table, int address) const { return word(table, address) != 0; }

RegisterBank::RegisterBank(int coils, int discrete_inputs, int holding, int input)
    : bits_{std::vector<std::uint8_t>(static_cast<std::size_t>(coils)),
            std::vector<std::uint8_t>(static_cast<std::size_t>(discrete_inputs))},
      registers_{std::vector<std::uint16_t>(static_cast<std::size_t>(holding)),
                 std::vector<std::uint16_t>(static_cast<std::size_t>(input))}
{
}

RegisterBank::RegisterBank(const RegisterMap &map)
    : RegisterBank(map.tableSize(Table::Coil), map.tableSize(Table::DiscreteInput), map.tableSize(Table::Holding),
                   map.tableSize(Table::Input))
{
}

int RegisterBank::size(Table table) const
{
    return static_cast<int>(isBitTable(table) ? bits_[static_cast<std::size_t>(bitIndex(table))].size()
                                              : registers_[static_cast<std::size_t>(wordIndex(table))].size());
}

namespace {
void checkAddress(const RegisterBank &bank, Table table, int address)
{
    if (address < 0 || address >= bank.size(table))
        throw std::out_of_range(tableName(table) + " " + std::to_string(address) + " is not served");
}
} // namespace

std::uint16_t RegisterBank::word(Table table, int address) const
{
    checkAddress(*this, table, address);
    return registers_[static_cast<std::size_t>(wordIndex(table))][static_cast<std::size_t>(address)];
}

bool RegisterBank::bit(Table table, int address) const
{
    checkAddress(*this, table, address);
    return bits_[static_cast<std::size_t>(bitIndex(table))][static_cast<std::size_t>(address)] != 0;
}

void RegisterBank::setWord(Table table, int address, std::uint16_t value)
{
    checkAddress(*this, table, address);
    registers_[static_cast<std::size_t>(wordIndex(table))][static_cast<std::size_t>(address)] = value;
}

void RegisterBank::setBit(Table table, int address, bool value)
{
    checkAddress(*this, table, address);
    bits_[static_cast<std::size_t>(bitIndex(table))][static_cast<std::size_t>(address)] = value ? 1 : 0;
}

void RegisterBank::setQuantity(const Quantity &q, double value)
{
    const std::vector<std::uint16_t> words = encodeQuantity(q, value);
    for (std::size_t i = 0; i < words.size(); ++i)
        setWord(q.table, q.address + static_cast<int>(i), words[i]);
}

void RegisterBank::setStatusBit(const BitRef &b, bool value)
{
    // The first bit carries the condition; the further OR-ed ones are left not holding it.
    for (const BitRef &other : b.any_of)
        setStatusBit(BitRef{other.name, other.table, other.address, other.bit, other.inverted, {}}, false);
    const bool raw = value != b.inverted;
    if (isBitTable(b.table)) {
        setBit(b.table, b.address, raw);
        return;
    }
    const auto mask = static_cast<std::uint16_t>(1u << b.bit);
    const std::uint16_t old = word(b.table, b.address);
    setWord(b.table, b.address, static_cast<std::uint16_t>(raw ? (old | mask) : (old & ~mask)));
}

const std::vector<std::uint16_t> &RegisterBank::words(Table table) const
{
    return registers_[static_cast<std::size_t>(wordIndex(table))];
}

const std::vector<std::uint8_t> &RegisterBank::bits(Table table) const
{
    return bits_[static_cast<std::size_t>(bitIndex(table))];
}

void ReadPlan::add(Table table, int address, int count) { wanted_.push_back({table, address, count}); }

std::vector<ReadBlock> ReadPlan::blocks() const
{
    std::vector<ReadBlock> sorted = wanted_;
    std::sort(sorted.begin(), sorted.end(), [](const ReadBlock &a, const ReadBlock &b) {
        return a.table != b.table ? a.table < b.table : a.address < b.address;
    });
    std::vector<ReadBlock> out;
    for (const ReadBlock &w : sorted) {
        const bool bits = isBitTable(w.table);
        const int max_count = bits ? 2000 : 125;
        if (!out.empty() && out.back().table == w.table) {
            // Only touching entries merge: a device may refuse a read through unmapped addresses.
            ReadBlock &last = out.back();
            const int end = std::max(last.address + last.count, w.address + w.count);
            if (w.address <= last.address + last.count && end - last.address <= max_count) {
                last.count = end - last.address;
                continue;
            }
        }
        out.push_back(w);
    }
    // A block longer than one request allows (a long record array) goes in pieces.
    std::vector<ReadBlock> split;
    for (const ReadBlock &b : out) {
        const int max_count = isBitTable(b.table) ? 2000 : 125;
        for (int first = 0; first < b.count; first += max_count)
            split.push_back({b.table, b.address + first, std::min(max_count, b.count - first)});
    }
    return split;
}

} // namespace starbench::hal::modbus
