#pragma once

// Frame checks: a CRC of 8 to 32 bits given by its parameters (the Rocksoft model:
// width, poly, init, refin, refout, xorout), an arithmetic sum or an XOR of the bytes.
// Named presets fill the parameters: crc16-ccitt-false, crc16-modbus, crc16-kermit,
// crc16-xmodem, crc32, crc32c, sum8, sum16, xor8.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace starbench::hal::telemetry {

struct CheckSpec {
    enum class Kind { Crc, Sum, Xor } kind = Kind::Crc;
    std::string name;       // the preset's name, or "crc"/"sum"/"xor" when given by parameters
    int width_bits = 16;    // CRC 8..32; sum 8, 16 or 32; xor 8
    std::uint32_t poly = 0;
    std::uint32_t init = 0;
    bool refin = false;
    bool refout = false;
    std::uint32_t xorout = 0;
    bool twos_complement = false;  // sum only: the check is the negated sum
    std::size_t size_bytes() const { return static_cast<std::size_t>((width_bits + 7) / 8); }
};

std::optional<CheckSpec> checkPreset(std::string_view name);
std::string checkPresetNames();

// A check computer; a CRC builds its byte table once.
class Checker {
public:
    explicit Checker(const CheckSpec &spec);
    std::uint32_t compute(const std::uint8_t *data, std::size_t size) const;
    const CheckSpec &spec() const { return spec_; }

private:
    CheckSpec spec_;
    std::uint32_t table_[256] = {};
    std::uint32_t mask_ = 0;
};

} // namespace starbench::hal::telemetry
