// The conversion of a camera's frames to 16-bit mono and the window arithmetic, on
// hand-made buffers.
#include "hal/camera/frame_conversion.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace starbench::hal {
namespace {

TEST(CameraFrameConversion, paddedRowsAreSkippedAndEightBitsScaled)
{
    // 3 x 2 pixels in rows of 5 bytes: the last two bytes of each row are padding.
    const std::vector<std::uint8_t> bytes{0, 1, 255, 99, 99, 10, 20, 30, 99, 99};
    const MonoFrame16 out = toMono16({bytes.data(), 3, 2, 5, 1, 1});
    EXPECT_EQ(out.source_bits, 8);
    EXPECT_EQ(out.pixels, (std::vector<std::uint16_t>{0, 257, 65535, 2570, 5140, 7710}));
}

TEST(CameraFrameConversion, sixteenBitColourBecomesLumaWithoutScaling)
{
    const std::uint16_t bgra[] = {1000, 2000, 3000, 7, 0, 0, 65535, 7};  // two pixels, alpha ignored
    std::vector<std::uint8_t> bytes(sizeof(bgra));
    std::memcpy(bytes.data(), bgra, sizeof(bgra));
    const MonoFrame16 out = toMono16({bytes.data(), 2, 1, bytes.size(), 4, 2});
    EXPECT_EQ(out.source_bits, 16);
    ASSERT_EQ(out.pixels.size(), 2u);
    EXPECT_EQ(out.pixels[0], 2185);   // 0.299 * 3000 + 0.587 * 2000 + 0.114 * 1000
    EXPECT_EQ(out.pixels[1], 19595);  // 0.299 * 65535 = 19594.97
}

TEST(CameraFrameConversion, layoutsItCannotConvertAreRefusedByName)
{
    const std::vector<std::uint8_t> bytes(64, 0);
    EXPECT_THROW(toMono16({nullptr, 2, 2, 4, 1, 1}), std::invalid_argument);
    EXPECT_THROW(toMono16({bytes.data(), 0, 2, 4, 1, 1}), std::invalid_argument);
    try {
        toMono16({bytes.data(), 2, 2, 8, 2, 1});
        FAIL() << "two channels were converted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("2 channels per pixel"), std::string::npos) << e.what();
    }
    EXPECT_THROW(toMono16({bytes.data(), 2, 2, 16, 1, 4}), std::invalid_argument);  // 32-bit samples
    EXPECT_THROW(toMono16({bytes.data(), 4, 2, 3, 1, 1}), std::invalid_argument);   // rows too short
}

TEST(CameraFrameConversion, windowsAreClippedToTheDetector)
{
    const auto inside = clipWindow({10, 20, 30, 40}, 100, 80);
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->x, 10);
    EXPECT_EQ(inside->height, 40);
    const auto corner = clipWindow({-5, 70, 20, 20}, 100, 80);
    ASSERT_TRUE(corner);
    EXPECT_EQ(corner->x, 0);
    EXPECT_EQ(corner->width, 15);
    EXPECT_EQ(corner->height, 10);
    EXPECT_FALSE(clipWindow({100, 0, 5, 5}, 100, 80));
    EXPECT_FALSE(clipWindow({0, 0, 0, 5}, 100, 80));
    EXPECT_FALSE(clipWindow({-10, 0, 5, 5}, 100, 80));
    const auto huge = clipWindow({50, 50, 2147483647, 2147483647}, 100, 80);  // no overflow
    ASSERT_TRUE(huge);
    EXPECT_EQ(huge->width, 50);
    EXPECT_EQ(huge->height, 30);
}

} // namespace
} // namespace starbench::hal
