#include "core/spots/window_centroid.h"
#include "hal/api/device_fault.h"
#include "hal/replay/replay_star_sensor.h"
#include "replay_fixture.h"

#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>
#include <thread>

namespace starbench::hal {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

struct SpotCentre {
    double x_px;
    double y_px;
};
constexpr std::array<SpotCentre, 3> kSpots{{{20.3, 15.7}, {33.62, 24.15}, {45.9, 30.41}}};
constexpr std::array<double, 3> kTimestamps_s{0.1, 0.35, 0.6};

// Three 16-bit PNG frames with a spot each, listed with their timestamps.
void writePngReplay(const test::ReplayDir &dir)
{
    std::string frames = "\"frames\": [";
    for (std::size_t i = 0; i < kSpots.size(); ++i) {
        const std::string name = "f000" + std::to_string(i + 1) + ".png";
        test::writePng16(dir.file(name), kWidth, kHeight,
                         test::spotFrame(kWidth, kHeight, kSpots[i].x_px, kSpots[i].y_px, unsigned(i + 7)));
        frames += std::string(i ? ", " : "") + "{\"file\": \"" + name
                  + "\", \"timestamp_s\": " + std::to_string(kTimestamps_s[i]) + "}";
    }
    dir.writeSidecar(test::sidecarHead(kWidth, kHeight) + frames + "]}");
}

SpotMeasurement centroidOf(const Frame &frame)
{
    const ImageView16 view{frame.pixels.data(), frame.region.width, frame.region.height, frame.region.width,
                           frame.region.x, frame.region.y};
    const auto spot = centroidThresholdedCog(view, {});
    if (!spot)
        throw std::runtime_error("no spot in the frame");
    return *spot;
}

void expectDeviceFault(auto call, const std::string &needle)
{
    try {
        call();
        ADD_FAILURE() << "expected a DeviceFault mentioning '" << needle << "'";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

TEST(ReplaySensor, playsTheFramesInOrderWithTheSidecarMetadata)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string());
    EXPECT_EQ(sensor->info().width_px, kWidth);
    EXPECT_EQ(sensor->info().height_px, kHeight);
    EXPECT_DOUBLE_EQ(sensor->info().field_of_view_deg, 10.0);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 20.0);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 2.5);
    EXPECT_DOUBLE_EQ(sensor->temperatureC(), 18.5);
    EXPECT_EQ(sensor->frameCount(), 3u);
    for (std::size_t i = 0; i < kSpots.size(); ++i) {
        const Frame frame = sensor->captureFull();
        EXPECT_EQ(frame.region.x, 0);
        EXPECT_EQ(frame.region.y, 0);
        EXPECT_EQ(frame.region.width, kWidth);
        EXPECT_EQ(frame.region.height, kHeight);
        ASSERT_EQ(frame.pixels.size(), std::size_t(kWidth * kHeight));
        EXPECT_DOUBLE_EQ(frame.timestamp_s, kTimestamps_s[i]);
        EXPECT_EQ(frame.sequence, i + 1);
        EXPECT_FALSE(frame.truth.has_value());
        const SpotMeasurement spot = centroidOf(frame);
        EXPECT_NEAR(spot.x_px, kSpots[i].x_px, 0.05) << "frame " << i;
        EXPECT_NEAR(spot.y_px, kSpots[i].y_px, 0.05) << "frame " << i;
    }
    expectDeviceFault([&] { sensor->captureFull(); }, "replay: all 3 frames have been played");
    expectDeviceFault([&] { sensor->captureWindow({0, 0, 8, 8}); }, "all 3 frames have been played");
}

TEST(ReplaySensor, windowsAreCutFromTheNextFrameAtTheirDetectorPlace)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string());
    const std::array<PixelWindow, 3> windows{{{13, 9, 15, 13}, {27, 17, 14, 16}, {39, 24, 13, 13}}};
    for (std::size_t i = 0; i < windows.size(); ++i) {
        const Frame frame = sensor->captureWindow(windows[i]);
        EXPECT_EQ(frame.region.x, windows[i].x);
        EXPECT_EQ(frame.region.y, windows[i].y);
        EXPECT_EQ(frame.region.width, windows[i].width);
        EXPECT_EQ(frame.region.height, windows[i].height);
        ASSERT_EQ(frame.pixels.size(), std::size_t(windows[i].width * windows[i].height));
        EXPECT_DOUBLE_EQ(frame.timestamp_s, kTimestamps_s[i]);
        EXPECT_EQ(frame.sequence, i + 1);
        const SpotMeasurement spot = centroidOf(frame);
        EXPECT_NEAR(spot.x_px, kSpots[i].x_px, 0.05) << "window " << i;
        EXPECT_NEAR(spot.y_px, kSpots[i].y_px, 0.05) << "window " << i;
    }
}

TEST(ReplaySensor, windowsAreClippedAndAnEmptyOneLeavesTheFrameUnplayed)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string());
    const auto reference = openReplaySensor(dir.path().string());
    const Frame full = reference->captureFull();

    expectDeviceFault([&] { sensor->captureWindow({kWidth, 0, 10, 10}); }, "outside the 64 x 48 px detector");
    expectDeviceFault([&] { sensor->captureWindow({-20, -20, 20, 5}); }, "outside");
    EXPECT_EQ(sensor->framesPlayed(), 0u);

    const Frame clipped = sensor->captureWindow({58, -3, 10, 7});
    EXPECT_EQ(clipped.region.x, 58);
    EXPECT_EQ(clipped.region.y, 0);
    EXPECT_EQ(clipped.region.width, 6);
    EXPECT_EQ(clipped.region.height, 4);
    EXPECT_DOUBLE_EQ(clipped.timestamp_s, kTimestamps_s[0]);
    ASSERT_EQ(clipped.pixels.size(), 24u);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 6; ++col)
            EXPECT_EQ(clipped.pixels[std::size_t(row * 6 + col)], full.pixels[std::size_t(row * kWidth + 58 + col)]);
}

TEST(ReplaySensor, loopingStartsAgainWithTimestampsThatKeepGoing)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string(), {.loop = true});
    std::vector<Frame> frames;
    for (int i = 0; i < 7; ++i)
        frames.push_back(sensor->captureFull());
    // Three frames 0.25 s apart: one pass lasts 0.75 s.
    EXPECT_NEAR(frames[3].timestamp_s, 0.85, 1e-9);
    EXPECT_NEAR(frames[5].timestamp_s, 1.35, 1e-9);
    EXPECT_NEAR(frames[6].timestamp_s, 1.6, 1e-9);
    EXPECT_EQ(frames[6].sequence, 7u);
    EXPECT_EQ(frames[4].pixels, frames[1].pixels);
    EXPECT_NE(frames[4].pixels, frames[0].pixels);
}

TEST(ReplaySensor, acceptsOnlyTheRecordedExposureAndGain)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string());
    EXPECT_NO_THROW(sensor->setExposure(20.0));
    EXPECT_NO_THROW(sensor->setGain(2.5));
    expectDeviceFault([&] { sensor->setExposure(30.0); }, "recorded at an exposure of 20 ms");
    expectDeviceFault([&] { sensor->setExposure(30.0); }, "cannot change the exposure");
    expectDeviceFault([&] { sensor->setGain(1.0); }, "recorded at a gain of 2.5 e-/ADU");
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 20.0);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 2.5);
}

TEST(ReplaySensor, hasNoAttitudeStream)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string());
    expectDeviceFault([&] { sensor->nextAttitude(); }, "no attitude stream");
    expectDeviceFault([&] { sensor->setAttitudeRate(5.0); }, "no attitude stream");
    EXPECT_EQ(sensor->attitudeRateHz(), 0.0);
    EXPECT_EQ(sensor->framesPlayed(), 0u);
}

TEST(ReplaySensor, concurrentCapturesEachGetTheirOwnFrame)
{
    test::ReplayDir dir;
    writePngReplay(dir);
    const auto sensor = openReplaySensor(dir.path().string(), {.loop = true});
    std::array<std::vector<std::uint64_t>, 2> sequences;
    std::vector<std::thread> threads;
    for (auto &seen : sequences)
        threads.emplace_back([&sensor, &seen] {
            for (int i = 0; i < 15; ++i)
                seen.push_back(sensor->captureWindow({10, 10, 20, 20}).sequence);
        });
    for (auto &thread : threads)
        thread.join();
    std::set<std::uint64_t> all(sequences[0].begin(), sequences[0].end());
    all.insert(sequences[1].begin(), sequences[1].end());
    EXPECT_EQ(all.size(), 30u);
    EXPECT_EQ(*all.begin(), 1u);
    EXPECT_EQ(*all.rbegin(), 30u);
    EXPECT_EQ(sensor->framesPlayed(), 30u);
}

} // namespace
} // namespace starbench::hal
