#include "hal/modbus/register_codec.h"

#include <bit>
#include <cerrno>
#include <modbus.h>
#include <stdexcept>
#include <string>

namespace starbench::hal::modbus {

WordOrder parseWordOrder(std::string_view text)
{
    return kWordOrderNames.parse(text, "word order");
}

namespace {
std::uint16_t swapBytes(std::uint16_t w) { return static_cast<std::uint16_t>((w << 8) | (w >> 8)); }
} // namespace

std::int32_t decodeInt32(const RegisterPair &r, WordOrder order)
{
    std::uint16_t high = 0;
    std::uint16_t low = 0;
    switch (order) {
    case WordOrder::ABCD: high = r[0]; low = r[1]; break;
    case WordOrder::CDAB: high = r[1]; low = r[0]; break;
    case WordOrder::BADC: high = swapBytes(r[0]); low = swapBytes(r[1]); break;
    case WordOrder::DCBA: high = swapBytes(r[1]); low = swapBytes(r[0]); break;
    }
    return static_cast<std::int32_t>((static_cast<std::uint32_t>(high) << 16) | low);
}

RegisterPair encodeInt32(std::int32_t value, WordOrder order)
{
    const auto bits = static_cast<std::uint32_t>(value);
    const auto high = static_cast<std::uint16_t>(bits >> 16);
    const auto low = static_cast<std::uint16_t>(bits & 0xFFFFu);
    switch (order) {
    case WordOrder::ABCD: return {high, low};
    case WordOrder::CDAB: return {low, high};
    case WordOrder::BADC: return {swapBytes(high), swapBytes(low)};
    case WordOrder::DCBA: return {swapBytes(low), swapBytes(high)};
    }
    throw std::invalid_argument("invalid word order");
}

// Floats go through the integer shuffles: libmodbus 3.1.6's float helpers swap the
// ABCD and BADC layouts (tests/hal/register_codec_test.cpp pins the right ones).
float decodeFloat32(const RegisterPair &registers, WordOrder order)
{
    return std::bit_cast<float>(decodeInt32(registers, order));
}

RegisterPair encodeFloat32(float value, WordOrder order)
{
    return encodeInt32(std::bit_cast<std::int32_t>(value), order);
}

std::string exceptionText(int exception_code)
{
    if (exception_code < 1 || exception_code > 0xFF)
        throw std::invalid_argument("Modbus exception code must be 1..255, got " + std::to_string(exception_code));
    return modbus_strerror(MODBUS_ENOBASE + exception_code);
}

} // namespace starbench::hal::modbus
