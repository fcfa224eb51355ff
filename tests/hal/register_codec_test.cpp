#include "hal/modbus/register_codec.h"

#include <gtest/gtest.h>

namespace starbench::hal::modbus {
namespace {

TEST(RegisterCodec, floatOneInEveryWordOrder)
{
    // 1.0f is 0x3F800000: bytes A=3F B=80 C=00 D=00.
    EXPECT_EQ(encodeFloat32(1.0f, WordOrder::ABCD), (RegisterPair{0x3F80, 0x0000}));
    EXPECT_EQ(encodeFloat32(1.0f, WordOrder::CDAB), (RegisterPair{0x0000, 0x3F80}));
    EXPECT_EQ(encodeFloat32(1.0f, WordOrder::BADC), (RegisterPair{0x803F, 0x0000}));
    EXPECT_EQ(encodeFloat32(1.0f, WordOrder::DCBA), (RegisterPair{0x0000, 0x803F}));
}

TEST(RegisterCodec, integersAndFloatsShareTheLayout)
{
    for (WordOrder order : {WordOrder::ABCD, WordOrder::CDAB, WordOrder::BADC, WordOrder::DCBA}) {
        EXPECT_EQ(encodeInt32(0x3F800000, order), encodeFloat32(1.0f, order));
        EXPECT_EQ(decodeInt32(encodeInt32(-123456789, order), order), -123456789);
        EXPECT_FLOAT_EQ(decodeFloat32(encodeFloat32(-12.625f, order), order), -12.625f);
    }
    EXPECT_EQ(encodeInt32(0x11223344, WordOrder::DCBA), (RegisterPair{0x4433, 0x2211}));
}

TEST(RegisterCodec, linearScaleRoundTrips)
{
    const LinearScale millideg{0.001, -30.0};
    EXPECT_DOUBLE_EQ(millideg.toValue(30000.0), 0.0);
    EXPECT_DOUBLE_EQ(millideg.toRaw(millideg.toValue(12345.0)), 12345.0);
}

TEST(RegisterCodec, exceptionCodesHaveReadableTexts)
{
    EXPECT_EQ(exceptionText(1), "Illegal function");
    EXPECT_EQ(exceptionText(2), "Illegal data address");
    EXPECT_THROW(exceptionText(0), std::invalid_argument);
}

TEST(RegisterCodec, unknownWordOrderIsNamed)
{
    EXPECT_EQ(parseWordOrder("CDAB"), WordOrder::CDAB);
    try {
        parseWordOrder("ACBD");
        FAIL() << "an unknown word order was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("ACBD"), std::string::npos);
    }
}

} // namespace
} // namespace starbench::hal::modbus
