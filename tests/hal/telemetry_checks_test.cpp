// Frame checks against their published check values (the CRC of "123456789").
#include "hal/telemetry/checks.h"

#include <cstring>
#include <gtest/gtest.h>

namespace starbench::hal::telemetry {
namespace {

const std::uint8_t *digits() { return reinterpret_cast<const std::uint8_t *>("123456789"); }

std::uint32_t checkOf(const char *preset)
{
    const auto spec = checkPreset(preset);
    EXPECT_TRUE(spec) << preset;
    return spec ? Checker(*spec).compute(digits(), 9) : 0;
}

TEST(TelemetryChecks, presetsGiveTheirPublishedCheckValues)
{
    EXPECT_EQ(checkOf("crc16-ccitt-false"), 0x29B1u);
    EXPECT_EQ(checkOf("crc16-modbus"), 0x4B37u);
    EXPECT_EQ(checkOf("crc16-xmodem"), 0x31C3u);
    EXPECT_EQ(checkOf("crc16-kermit"), 0x2189u);
    EXPECT_EQ(checkOf("crc32"), 0xCBF43926u);
    EXPECT_EQ(checkOf("crc32c"), 0xE3069283u);
    EXPECT_EQ(checkOf("sum8"), 0xDDu);    // 0x31 + ... + 0x39 = 0x1DD
    EXPECT_EQ(checkOf("sum16"), 0x01DDu);
    EXPECT_EQ(checkOf("xor8"), 0x31u);
}

TEST(TelemetryChecks, aCrcGivenByItsParametersMatchesItsCatalogueEntry)
{
    CheckSpec crc8;  // CRC-8/SMBUS
    crc8.width_bits = 8;
    crc8.poly = 0x07;
    EXPECT_EQ(Checker(crc8).compute(digits(), 9), 0xF4u);
    CheckSpec maxim;  // CRC-8/MAXIM-DOW: reflected
    maxim.width_bits = 8;
    maxim.poly = 0x31;
    maxim.refin = maxim.refout = true;
    EXPECT_EQ(Checker(maxim).compute(digits(), 9), 0xA1u);
    CheckSpec genibus;  // CRC-16/GENIBUS: init and xorout
    genibus.width_bits = 16;
    genibus.poly = 0x1021;
    genibus.init = 0xFFFF;
    genibus.xorout = 0xFFFF;
    EXPECT_EQ(Checker(genibus).compute(digits(), 9), 0xD64Eu);
    CheckSpec bzip2;  // CRC-32/BZIP2: not reflected
    bzip2.width_bits = 32;
    bzip2.poly = 0x04C11DB7;
    bzip2.init = 0xFFFFFFFF;
    bzip2.xorout = 0xFFFFFFFF;
    EXPECT_EQ(Checker(bzip2).compute(digits(), 9), 0xFC891918u);
}

TEST(TelemetryChecks, aTwosComplementSumMakesTheFrameAddUpToZero)
{
    CheckSpec s = *checkPreset("sum8");
    s.twos_complement = true;
    const std::uint32_t c = Checker(s).compute(digits(), 9);
    EXPECT_EQ((0x1DDu + c) & 0xFFu, 0u);
    EXPECT_NE(c, 0u);
}

TEST(TelemetryChecks, aSingleFlippedBitChangesEveryCrc)
{
    std::uint8_t data[9];
    std::memcpy(data, digits(), 9);
    for (const char *preset : {"crc16-ccitt-false", "crc16-modbus", "crc32"}) {
        const Checker c(*checkPreset(preset));
        const std::uint32_t good = c.compute(data, 9);
        for (int bit = 0; bit < 72; ++bit) {
            data[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
            EXPECT_NE(c.compute(data, 9), good) << preset << " bit " << bit;
            data[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        }
    }
}

TEST(TelemetryChecks, unknownPresetsAreNotGuessed)
{
    EXPECT_FALSE(checkPreset("crc16"));
    EXPECT_FALSE(checkPreset("CRC32"));
}

} // namespace
} // namespace starbench::hal::telemetry
