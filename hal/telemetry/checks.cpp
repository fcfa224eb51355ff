#include "hal/telemetry/checks.h"

#include <array>

namespace starbench::hal::telemetry {
namespace {

std::uint32_t reflect(std::uint32_t value, int bits)
{
    std::uint32_t out = 0;
    for (int i = 0; i < bits; ++i)
        if (value & (1u << i))
            out |= 1u << (bits - 1 - i);
    return out;
}

CheckSpec crc(const char *name, int width, std::uint32_t poly, std::uint32_t init, bool reflected, std::uint32_t xorout)
{
    CheckSpec s;
    s.kind = CheckSpec::Kind::Crc;
    s.name = name;
    s.width_bits = width;
    s.poly = poly;
    s.init = init;
    s.refin = reflected;
    s.refout = reflected;
    s.xorout = xorout;
    return s;
}

} // namespace

std::optional<CheckSpec> checkPreset(std::string_view name)
{
    if (name == "crc16-ccitt-false" || name == "crc16-ccitt")
        return crc("crc16-ccitt-false", 16, 0x1021, 0xFFFF, false, 0);
    if (name == "crc16-xmodem")
        return crc("crc16-xmodem", 16, 0x1021, 0x0000, false, 0);
    if (name == "crc16-kermit")
        return crc("crc16-kermit", 16, 0x1021, 0x0000, true, 0);
    if (name == "crc16-modbus")
        return crc("crc16-modbus", 16, 0x8005, 0xFFFF, true, 0);
    if (name == "crc32")
        return crc("crc32", 32, 0x04C11DB7, 0xFFFFFFFF, true, 0xFFFFFFFF);
    if (name == "crc32c")
        return crc("crc32c", 32, 0x1EDC6F41, 0xFFFFFFFF, true, 0xFFFFFFFF);
    if (name == "sum8" || name == "sum16" || name == "sum32") {
        CheckSpec s;
        s.kind = CheckSpec::Kind::Sum;
        s.name = std::string(name);
        s.width_bits = name == "sum8" ? 8 : name == "sum16" ? 16 : 32;
        return s;
    }
    if (name == "xor8") {
        CheckSpec s;
        s.kind = CheckSpec::Kind::Xor;
        s.name = "xor8";
        s.width_bits = 8;
        return s;
    }
    return std::nullopt;
}

std::string checkPresetNames()
{
    return "crc16-ccitt-false, crc16-xmodem, crc16-kermit, crc16-modbus, crc32, crc32c, sum8, sum16, sum32, xor8, or "
           "\"crc\", \"sum\", \"xor\" with their parameters";
}

Checker::Checker(const CheckSpec &spec) : spec_(spec)
{
    const int w = spec_.width_bits;
    mask_ = w >= 32 ? 0xFFFFFFFFu : ((1u << w) - 1u);
    if (spec_.kind != CheckSpec::Kind::Crc)
        return;
    if (spec_.refin) {
        const std::uint32_t poly = reflect(spec_.poly & mask_, w);
        for (std::uint32_t b = 0; b < 256; ++b) {
            std::uint32_t c = b;
            for (int i = 0; i < 8; ++i)
                c = (c & 1u) ? (c >> 1) ^ poly : c >> 1;
            table_[b] = c & mask_;
        }
    } else {
        // Processed in a register aligned to bit 31, so widths below 8 bits need no special case.
        const std::uint32_t poly = (spec_.poly & mask_) << (32 - w);
        for (std::uint32_t b = 0; b < 256; ++b) {
            std::uint32_t c = b << 24;
            for (int i = 0; i < 8; ++i)
                c = (c & 0x80000000u) ? (c << 1) ^ poly : c << 1;
            table_[b] = c;
        }
    }
}

std::uint32_t Checker::compute(const std::uint8_t *data, std::size_t size) const
{
    const int w = spec_.width_bits;
    switch (spec_.kind) {
    case CheckSpec::Kind::Sum: {
        std::uint32_t sum = 0;
        for (std::size_t i = 0; i < size; ++i)
            sum += data[i];
        if (spec_.twos_complement)
            sum = 0u - sum;
        return sum & mask_;
    }
    case CheckSpec::Kind::Xor: {
        std::uint32_t x = 0;
        for (std::size_t i = 0; i < size; ++i)
            x ^= data[i];
        return x & mask_;
    }
    case CheckSpec::Kind::Crc: break;
    }
    std::uint32_t c = 0;
    if (spec_.refin) {
        c = reflect(spec_.init & mask_, w);
        for (std::size_t i = 0; i < size; ++i)
            c = (c >> 8) ^ table_[(c ^ data[i]) & 0xFFu];
        if (!spec_.refout)
            c = reflect(c, w);
    } else {
        c = (spec_.init & mask_) << (32 - w);
        for (std::size_t i = 0; i < size; ++i)
            c = (c << 8) ^ table_[((c >> 24) ^ data[i]) & 0xFFu];
        c >>= (32 - w);
        if (spec_.refout)
            c = reflect(c, w);
    }
    return (c ^ spec_.xorout) & mask_;
}

} // namespace starbench::hal::telemetry
