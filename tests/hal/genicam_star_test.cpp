// The genicam backend against an ArvGvFakeCamera in this process whose frames show a star
// rendered by the simulator's spot renderer: the star-sensor conformance suite through a
// real GigE Vision stack on 127.0.0.1, and centroids checked against the star's truth.
#include "core/spots/centroid_estimators.h"
#include "core/spots/image_view.h"
#include "genicam_fake.h"
#include "hal/api/device_fault.h"
#include "hal/camera/genicam_star_sensor.h"
#include "hal/conformance/star_sensor_conformance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <memory>
#include <optional>

namespace starbench::hal {
namespace {

test::StarFakeCamera &starCamera()
{
    static test::StarFakeCamera camera(test::fakeSerial("S"), test::FakeStar{130.37, 97.81, 2.0e6});
    return camera;
}

GenicamConfig starConfig() { return test::starFakeConfig(starCamera().serial()); }

// The spot in a 15 x 15 window about `near`, by the iteratively weighted centre of gravity.
std::optional<SpotMeasurement> spotNear(const Frame &f, double x_px, double y_px)
{
    const int x0 = static_cast<int>(std::lround(x_px)) - 7;
    const int y0 = static_cast<int>(std::lround(y_px)) - 7;
    ImageView16 view{f.pixels.data() + static_cast<std::size_t>(y0) * f.region.width + x0, 15, 15, f.region.width, x0, y0};
    return centroidWindow(view, CentroidEstimator::IterativeWeightedCog);
}

// The star's ADU in a 15 x 15 window about it above the mean of a 32 x 32 patch far from it.
double starSignalAdu(const Frame &f, double x_px, double y_px, int background_x, int background_y)
{
    const auto at = [&](int x, int y) { return static_cast<double>(f.pixels[static_cast<std::size_t>(y) * f.region.width + x]); };
    double background = 0.0;
    for (int y = background_y; y < background_y + 32; ++y)
        for (int x = background_x; x < background_x + 32; ++x)
            background += at(x, y) / (32.0 * 32.0);
    double sum = 0.0;
    const int x0 = static_cast<int>(std::lround(x_px)) - 7;
    const int y0 = static_cast<int>(std::lround(y_px)) - 7;
    for (int y = y0; y < y0 + 15; ++y)
        for (int x = x0; x < x0 + 15; ++x)
            sum += at(x, y) - background;
    return sum;
}

} // namespace

namespace conformance {
namespace {

BenchFactory starFactory()
{
    BenchFactory factory{"GenicamStarFake", [] {
                             Bench bench;
                             bench.description = "in-process Aravis fake camera rendering a star";
                             bench.clock = std::make_shared<test::WallClock>();
                             bench.star_sensor = openGenicamSensor(starConfig(), bench.clock);
                             return bench;
                         }};
    factory.sensor_settings_adjustable = true;
    return factory;
}

INSTANTIATE_TEST_SUITE_P(GenicamStar, StarSensorConformance, testing::Values(starFactory()), factoryName);

} // namespace
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StarSensorAttitudeConformance);
} // namespace conformance

namespace {

// Eight captures in `pixel_format`: each centroid within 0.05 px of the truth, their
// mean within 0.02 px; the frames are delivered in that format's ADU.
void expectCentroidsMatchTruth(const std::string &pixel_format, std::uint16_t saturation_adu)
{
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = starConfig();
    c.pixel_format = pixel_format;
    const auto sensor = openGenicamSensor(c, clock);
    ASSERT_EQ(sensor->pixelFormat(), pixel_format);
    EXPECT_EQ(sensor->info().saturation_adu, saturation_adu);
    const test::FakeStar truth{130.37, 97.81, 2.0e6};
    starCamera().setStar(truth);
    double sum_dx = 0.0, sum_dy = 0.0;
    constexpr int kFrames = 8;
    for (int i = 0; i < kFrames; ++i) {
        const Frame f = sensor->captureFull();
        EXPECT_LE(*std::max_element(f.pixels.begin(), f.pixels.end()), saturation_adu);
        const std::optional<SpotMeasurement> spot = spotNear(f, truth.x_px, truth.y_px);
        ASSERT_TRUE(spot.has_value()) << "no star in " << pixel_format << " frame " << f.sequence;
        EXPECT_NEAR(spot->x_px, truth.x_px, 0.05);
        EXPECT_NEAR(spot->y_px, truth.y_px, 0.05);
        sum_dx += spot->x_px - truth.x_px;
        sum_dy += spot->y_px - truth.y_px;
    }
    EXPECT_NEAR(sum_dx / kFrames, 0.0, 0.02);
    EXPECT_NEAR(sum_dy / kFrames, 0.0, 0.02);
}

TEST(GenicamStarFake, centroidsOfTheStreamedFramesMatchTheRenderedStar)
{
    expectCentroidsMatchTruth("Mono16", 65535);
}

TEST(GenicamStarFake, centroidsOfMono12FramesMatchTheRenderedStar)
{
    expectCentroidsMatchTruth("Mono12", 4095);
}

// Mono12p: the fake packs two pixels in three bytes as PFNC has it; the backend unpacks.
TEST(GenicamStarFake, centroidsOfPackedMono12pFramesMatchTheRenderedStar)
{
    expectCentroidsMatchTruth("Mono12p", 4095);
}

// The fake's conversion gain is 4 / GainRaw e-/ADU (fakeConversionGain), and it renders so.
TEST(GenicamStarFake, setGainInElectronsPerAduLandsTheGainRawItNeedsAndReadsItBack)
{
    const auto clock = std::make_shared<test::WallClock>();
    const auto sensor = openGenicamSensor(starConfig(), clock);
    const test::FakeStar truth{130.37, 97.81, 2.0e6};
    starCamera().setStar(truth);
    EXPECT_DOUBLE_EQ(sensor->deviceGain(), 4.0);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 1.0);
    const double signal_at_1 = starSignalAdu(sensor->captureFull(), truth.x_px, truth.y_px, 200, 200);

    sensor->setGain(2.0);  // 4 / 2 = GainRaw 2
    const auto gain_reply = [&] {
        for (const GenicamFeatureReply &r : sensor->replies())
            if (r.feature == "GainRaw")
                return r;
        return GenicamFeatureReply{};
    };
    EXPECT_EQ(gain_reply().feature, "GainRaw");
    EXPECT_DOUBLE_EQ(gain_reply().requested, 2.0);
    EXPECT_DOUBLE_EQ(gain_reply().applied, 2.0);
    EXPECT_DOUBLE_EQ(gain_reply().max, 10.0);
    EXPECT_DOUBLE_EQ(sensor->deviceGain(), 2.0);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 2.0);
    const double signal_at_2 = starSignalAdu(sensor->captureFull(), truth.x_px, truth.y_px, 200, 200);
    // The same photons in half as many ADU.
    EXPECT_NEAR(signal_at_2 / signal_at_1, 0.5, 0.05) << signal_at_1 << " ADU at 1 e-/ADU, " << signal_at_2 << " at 2";

    // 3 e-/ADU needs GainRaw 4/3; the integer feature takes 1, so 4 e-/ADU is what applies.
    sensor->setGain(3.0);
    EXPECT_NEAR(gain_reply().requested, 4.0 / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(gain_reply().applied, 1.0);
    EXPECT_DOUBLE_EQ(sensor->deviceGain(), 1.0);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 4.0);
    EXPECT_THROW(sensor->setGain(0.0), DeviceFault);
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 4.0);
    sensor->setGain(1.0);
}

TEST(GenicamStarFake, aCaptureAfterTheStarMovesShowsItWhereItWent)
{
    const auto clock = std::make_shared<test::WallClock>();
    const auto sensor = openGenicamSensor(starConfig(), clock);
    starCamera().setStar({60.2, 180.6, 2.0e6});
    const Frame before = sensor->captureFull();
    ASSERT_TRUE(spotNear(before, 60.2, 180.6).has_value());
    // Free-running, a frame exposed before the request is never the answer to it.
    starCamera().setStar({200.7, 40.3, 2.0e6});
    const Frame after = sensor->captureFull();
    const std::optional<SpotMeasurement> moved = spotNear(after, 200.7, 40.3);
    ASSERT_TRUE(moved.has_value()) << "the first capture after the move still shows the old star";
    EXPECT_NEAR(moved->x_px, 200.7, 0.05);
    EXPECT_NEAR(moved->y_px, 40.3, 0.05);
    EXPECT_FALSE(spotNear(after, 60.2, 180.6).has_value());
    EXPECT_GT(after.timestamp_s, before.timestamp_s);
    EXPECT_LE(after.timestamp_s, clock->nowS());
}

TEST(GenicamStarFake, framesWithLostPacketsAreSkippedAndNeverCentroided)
{
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = starConfig();
    c.frame_rate_hz = 100.0;
    c.exposure_ms = 2.0;
    const auto sensor = openGenicamSensor(c, clock);
    const test::FakeStar truth{128.4, 128.6, 1.0e7};
    starCamera().setStar(truth);
    starCamera().setLostPacketRatio(0.004);  // about 1 in 2 frames of 128 KiB lose a packet
    int captured = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while ((sensor->counters().skipped < 5 || captured < 10) && std::chrono::steady_clock::now() < deadline) {
        const Frame f = sensor->captureFull();
        ++captured;
        const std::optional<SpotMeasurement> spot = spotNear(f, truth.x_px, truth.y_px);
        ASSERT_TRUE(spot.has_value());
        EXPECT_NEAR(spot->x_px, truth.x_px, 0.05);
        EXPECT_NEAR(spot->y_px, truth.y_px, 0.05);
    }
    starCamera().setLostPacketRatio(0.0);
    const GenicamStreamCounters counts = sensor->counters();
    EXPECT_GE(counts.skipped, 5u);
    EXPECT_GT(counts.missing_packets, 0u);
    EXPECT_EQ(counts.resend_requests, 0u);  // the fake offers no resend, so none is asked for
}

} // namespace
} // namespace starbench::hal
