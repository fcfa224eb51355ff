#pragma once

#include "core/json/enum_names.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace starbench::hal::modbus {

// How a 32-bit value is spread over two 16-bit registers. Letters name the bytes of the
// big-endian value A B C D in the order they arrive.
enum class WordOrder {
    ABCD,  // big-endian, high word first (the Modbus convention)
    CDAB,  // low word first
    BADC,  // bytes swapped within each word
    DCBA,  // little-endian
};

inline constexpr json::EnumNames<WordOrder, 4> kWordOrderNames{{{
    {WordOrder::ABCD, "ABCD"},
    {WordOrder::CDAB, "CDAB"},
    {WordOrder::BADC, "BADC"},
    {WordOrder::DCBA, "DCBA"},
}}};

// Parses "ABCD", "CDAB", "BADC" or "DCBA"; throws std::invalid_argument naming the text.
WordOrder parseWordOrder(std::string_view text);

using RegisterPair = std::array<std::uint16_t, 2>;

float decodeFloat32(const RegisterPair &registers, WordOrder order);
RegisterPair encodeFloat32(float value, WordOrder order);
std::int32_t decodeInt32(const RegisterPair &registers, WordOrder order);
RegisterPair encodeInt32(std::int32_t value, WordOrder order);

// The readable text of a Modbus exception code from a device's reply (1 illegal
// function, 2 illegal data address, ...), as libmodbus words it.
std::string exceptionText(int exception_code);

// A register's engineering value: value = raw * scale + offset (e.g. 0.001 deg per count).
struct LinearScale {
    double scale = 1.0;
    double offset = 0.0;
    double toValue(double raw) const { return raw * scale + offset; }
    double toRaw(double value) const { return (value - offset) / scale; }
};

} // namespace starbench::hal::modbus
