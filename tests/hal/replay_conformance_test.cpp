// The star sensor conformance suite against ReplayStarSensor on recorded PNG frames: every
// detector case. The attitude suite is not run: recorded frames carry no attitude output
// (replay_playback_test.cpp checks that it says so). Recorded frames keep their exposure
// and gain, so the suite expects those changes refused.
#include "hal/conformance/star_sensor_conformance.h"
#include "hal/replay/replay_star_sensor.h"
#include "replay_fixture.h"

#include <string>

namespace starbench::hal::conformance {
namespace {

constexpr int kWidth = 160;  // the suite's windows need at least 132 x 224
constexpr int kHeight = 240;
constexpr int kFrames = 3;

// One folder of frames for the whole program, written once; each bench opens it afresh.
const test::ReplayDir &recordedFrames()
{
    static const test::ReplayDir dir;
    static const bool written = [] {
        std::string frames = "\"frames\": [";
        for (int i = 0; i < kFrames; ++i) {
            const std::string name = "f" + std::to_string(i) + ".png";
            test::writePng16(dir.file(name), kWidth, kHeight,
                             test::spotFrame(kWidth, kHeight, 40.0 + 30.0 * i, 100.0 + 20.0 * i, unsigned(i + 1)));
            frames += std::string(i ? ", " : "") + "{\"file\": \"" + name +
                      "\", \"timestamp_s\": " + std::to_string(0.5 + 0.25 * i) + "}";
        }
        dir.writeSidecar(test::sidecarHead(kWidth, kHeight) + frames + "]}");
        return true;
    }();
    (void)written;
    return dir;
}

BenchFactory replayFactory()
{
    BenchFactory factory{"ReplayPngFrames", [] {
                             Bench bench;
                             bench.description = "recorded PNG frames, looped";
                             // Looped: a suite case may take more captures than there are frames.
                             bench.star_sensor =
                                 openReplaySensor(recordedFrames().path().string(), ReplayOptions{true});
                             return bench;
                         }};
    factory.sensor_settings_adjustable = false;
    return factory;
}

INSTANTIATE_TEST_SUITE_P(Replay, StarSensorConformance, testing::Values(replayFactory()), factoryName);

} // namespace

// The attitude suite does not apply to recorded frames (see the top of this file).
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StarSensorAttitudeConformance);

} // namespace starbench::hal::conformance
