#include "core/json/json_error.h"
#include "core/spots/window_centroid.h"
#include "hal/api/device_fault.h"
#include "hal/replay/replay_manifest.h"
#include "hal/replay/replay_star_sensor.h"
#include "replay_fixture.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>

#include <string>

namespace starbench::hal {
namespace {

using testing_support::expectInvalid;

constexpr int kWidth = 40;
constexpr int kHeight = 32;

std::vector<std::uint16_t> frameWithSpotAt(double x_px, unsigned seed)
{
    return test::spotFrame(kWidth, kHeight, x_px, 16.0, seed);
}

double spotXOf(const Frame &frame)
{
    const ImageView16 view{frame.pixels.data(), frame.region.width, frame.region.height, frame.region.width,
                           frame.region.x, frame.region.y};
    const auto spot = centroidThresholdedCog(view, {});
    return spot ? spot->x_px : -1.0;
}

// A valid directory: one 40 x 32 PNG, listed once.
void writeOnePng(const test::ReplayDir &dir)
{
    test::writePng16(dir.file("a.png"), kWidth, kHeight, frameWithSpotAt(12.0, 1));
}

std::string oneFrameList() { return "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0}]"; }

TEST(ReplaySidecar, framesOfAFitsCubeAreChosenByHdu)
{
    test::ReplayDir dir;
    test::writeFits16(dir.file("cube.fits"), kWidth, kHeight,
                      {frameWithSpotAt(10.25, 1), frameWithSpotAt(20.5, 2), frameWithSpotAt(30.75, 3)});
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight)
                     + "\"frames\": [{\"file\": \"cube.fits\", \"hdu\": 2, \"timestamp_s\": 5.0},"
                       " {\"file\": \"cube.fits\", \"hdu\": 0, \"timestamp_s\": 5.5}]}");
    const auto sensor = openReplaySensor(dir.path().string());
    ASSERT_EQ(sensor->frameCount(), 2u);
    const Frame first = sensor->captureFull();
    const Frame second = sensor->captureWindow({3, 9, 15, 14});
    EXPECT_DOUBLE_EQ(first.timestamp_s, 5.0);
    EXPECT_DOUBLE_EQ(second.timestamp_s, 5.5);
    EXPECT_NEAR(spotXOf(first), 30.75, 0.05);
    EXPECT_NEAR(spotXOf(second), 10.25, 0.05);
}

TEST(ReplaySidecar, aPatternTakesTheFilesInNameOrderAtTheFrameInterval)
{
    test::ReplayDir dir;
    test::writeFits16(dir.file("s02.fits"), kWidth, kHeight, {frameWithSpotAt(22.0, 2)});
    test::writeFits16(dir.file("s01.fits"), kWidth, kHeight, {frameWithSpotAt(11.0, 1)});
    test::writeFits16(dir.file("s03.fits"), kWidth, kHeight, {frameWithSpotAt(33.0, 3), frameWithSpotAt(8.0, 4)});
    test::writePng16(dir.file("s04.png"), kWidth, kHeight, frameWithSpotAt(5.0, 5));  // not *.fits
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight) + "\"pattern\": \"s*.fits\", \"frame_interval_s\": 0.2}");
    const auto sensor = openReplaySensor(dir.path().string());
    ASSERT_EQ(sensor->frameCount(), 4u);  // the cube s03 gives two
    const std::array<double, 4> expected_x{11.0, 22.0, 33.0, 8.0};
    for (std::size_t i = 0; i < expected_x.size(); ++i) {
        const Frame frame = sensor->captureFull();
        EXPECT_NEAR(frame.timestamp_s, 0.2 * double(i), 1e-12);
        EXPECT_NEAR(spotXOf(frame), expected_x[i], 0.05) << "frame " << i;
    }
    EXPECT_THROW(sensor->captureFull(), DeviceFault);
}

TEST(ReplaySidecar, filePatternsMatchLikeAShellGlob)
{
    EXPECT_TRUE(matchesFilePattern("f0001.fits", "*.fits"));
    EXPECT_TRUE(matchesFilePattern("f0001.fits", "f????.fits"));
    EXPECT_TRUE(matchesFilePattern("a.b.fits", "*.*s"));
    EXPECT_FALSE(matchesFilePattern("f0001.fits.bak", "*.fits"));
    EXPECT_FALSE(matchesFilePattern("f001.fits", "f????.fits"));
    EXPECT_FALSE(matchesFilePattern("frames.json", "*.fits"));
}

TEST(ReplaySidecar, aFrameOfAnotherSizeIsNamed)
{
    test::ReplayDir dir;
    writeOnePng(dir);
    test::writePng16(dir.file("b.png"), 30, kHeight, test::spotFrame(30, kHeight, 12.0, 16.0, 2));
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight)
                     + "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0},"
                       " {\"file\": \"b.png\", \"timestamp_s\": 2.0}]}");
    expectInvalid([&] { openReplaySensor(dir.path().string()); }, "frames[1] (b.png, frame 0) is 30 x 32 px");
    expectInvalid([&] { openReplaySensor(dir.path().string()); }, "the sensor is 40 x 32 px");
}

// Each case: what follows the sidecar's fixed head, and the text its error must contain.
struct BadSidecar {
    std::string head;
    std::string rest;
    std::string needle;
};

TEST(ReplaySidecar, badSidecarsAreRefusedNamingTheField)
{
    const std::string good = test::sidecarHead(kWidth, kHeight);
    const std::vector<BadSidecar> cases{
        {good, "\"frames\": []}", "frames.json: frames: expected a non-empty array, got an empty array"},
        {good, "\"frames\": [{\"timestamp_s\": 1.0}]}", "frames.json: frames[0].file: expected a non-empty string, got nothing"},
        {good, "\"frames\": [{\"file\": \"a.png\"}]}", "frames.json: frames[0].timestamp_s: expected a number in s, got nothing"},
        {good, "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0, \"hdu\": 1}]}",
         "frames.json: frames[0].hdu: expected a whole number in 0 .. 0 (the frames of a.png), got 1"},
        {good, "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0}, {\"file\": \"a.png\", \"timestamp_s\": 0.5}]}",
         "frames.json: frames[1].timestamp_s: expected a time at least the previous frame's 1 s, got 0.5 s"},
        {good, "\"frames\": [{\"file\": \"missing.png\", \"timestamp_s\": 1.0}]}", "frames[0] (missing.png)"},
        {good, "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0, \"hud\": 0}]}",
         "frames.json: frames[0].hud: expected one of file, timestamp_s, hdu, got an unknown key"},
        {good, "\"frames\": [{\"file\": \"b.png\", \"file\": \"a.png\", \"timestamp_s\": 1.0}]}",
         "frames.json: frames[0].file: expected each key once, got a second \"file\""},
        {good, oneFrameList() + ", \"pattern\": \"*.png\", \"frame_interval_s\": 1}", "frames.json: frames: expected either \"frames\" or \"pattern\" (with \"frame_interval_s\"), got both"},
        {good, "\"pattern\": \"*.tif\", \"frame_interval_s\": 1}", "frames.json: pattern: expected a pattern matching a file in "},
        {good, "\"pattern\": \"*.png\"}", "frames.json: frame_interval_s: expected a number above 0 s, got nothing"},
        {good, "\"pattern\": \"*.png\", \"frame_interval_s\": -1}", "frames.json: frame_interval_s: expected a number above 0 s, got -1"},
        {"{\"schema\": \"other\", \"version\": 1, ", oneFrameList() + "}", "frames.json: schema: expected \"starbench.replay\", got \"other\""},
        {"{\"schema\": \"starbench.replay\", \"version\": 2, ", oneFrameList() + "}",
         "frames.json: version: expected a whole number in 1 .. 1, got 2"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": -40, \"height_px\": 32,"
         " \"field_of_view_deg\": 10}, \"exposure_ms\": 20, \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: sensor.width_px: expected a whole number in 1 .. 65536 px, got -40"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32.5,"
         " \"field_of_view_deg\": 10}, \"exposure_ms\": 20, \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: sensor.height_px: expected a whole number in 1 .. 65536 px, got 32.5"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32},"
         " \"exposure_ms\": 20, \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: sensor.field_of_view_deg: expected a number in 0 .. 180 deg (0 and 180 excluded), got nothing"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32,"
         " \"field_of_view_deg\": 10, \"adc_bits\": 12, \"saturation_adu\": 5000}, \"exposure_ms\": 20,"
         " \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: sensor.saturation_adu: expected a whole number in 1 .. 4095 ADU, got 5000"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32,"
         " \"field_of_view_deg\": 10}, \"exposure_ms\": 0, \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: exposure_ms: expected a number above 0 ms, got 0"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32,"
         " \"field_of_view_deg\": 10}, \"exposure_ms\": 20, \"temperature_c\": 18.5, ",
         oneFrameList() + "}", "frames.json: gain_e_per_adu: expected a number above 0 e/ADU, got nothing"},
        {"{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": 40, \"height_px\": 32,"
         " \"field_of_view_deg\": 10}, \"exposure_ms\": 20, \"gain_e_per_adu\": 2.5, \"temperature_c\": \"warm\", ",
         oneFrameList() + "}", "frames.json: temperature_c: expected a number in degC, got a string \"warm\""},
        {good, "\"frames\": [", "frames.json: expected JSON, got malformed JSON at offset"},
    };
    for (const BadSidecar &bad : cases) {
        test::ReplayDir dir;
        writeOnePng(dir);
        dir.writeSidecar(bad.head + bad.rest);
        SCOPED_TRACE(bad.head + bad.rest);
        expectInvalid([&] { openReplaySensor(dir.path().string()); }, bad.needle);
        expectInvalid([&] { openReplaySensor(dir.path().string()); }, "frames.json");
    }
}

// The one error shape, taken apart: the sidecar's path, the key path, expected, got.
TEST(ReplaySidecar, anErrorNamesTheFileKeyPathExpectedAndGot)
{
    test::ReplayDir dir;
    writeOnePng(dir);
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight) + "\"frames\": [{\"file\": \"a.png\", \"timestamp_s\": 1.0, \"hdu\": -2}]}");
    try {
        openReplaySensor(dir.path().string());
        ADD_FAILURE() << "a negative hdu was accepted";
    } catch (const json::JsonFieldError &e) {
        EXPECT_EQ(e.source(), (dir.path() / "frames.json").string());
        EXPECT_EQ(e.path(), "frames[0].hdu");
        EXPECT_EQ(e.expected(), "a whole number in 0 .. 1048576");
        EXPECT_EQ(e.got(), "-2");
    }
}

TEST(ReplaySidecar, aCubeListedWithoutHduIsRefused)
{
    test::ReplayDir dir;
    test::writeFits16(dir.file("cube.fits"), kWidth, kHeight, {frameWithSpotAt(10.0, 1), frameWithSpotAt(20.0, 2)});
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight) + "\"frames\": [{\"file\": \"cube.fits\", \"timestamp_s\": 0}]}");
    expectInvalid([&] { openReplaySensor(dir.path().string()); },
                  "frames.json: frames[0].hdu: expected the frame's index (cube.fits holds 2 frames), got nothing");
}

TEST(ReplaySidecar, aMissingDirectoryOrSidecarIsNamed)
{
    test::ReplayDir dir;
    expectInvalid([&] { openReplaySensor((dir.path() / "nowhere").string()); }, "nowhere");
    expectInvalid([&] { openReplaySensor(dir.path().string()); }, "frames.json: expected the replay sidecar, got no such file");
}

} // namespace
} // namespace starbench::hal
