// The genicam backend against an ArvGvFakeCamera in this process whose frames show a star
// rendered by the simulator's spot renderer: the star-sensor conformance suite through a
// real GigE Vision stack on 127.0.0.1, and centroids checked against the star's truth.
#include "core/spots/centroid_estimators.h"
#include "core/spots/image_view.h"
#include "genicam_fake.h"
#include "hal/camera/genicam_star_sensor.h"
#include "hal/conformance/star_sensor_conformance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>

namespace starbench::hal {
namespace {

test::StarFakeCamera &starCamera()
{
    static test::StarFakeCamera camera(test::fakeSerial("S"), test::FakeStar{130.37, 97.81, 2.0e6});
    return camera;
}

GenicamConfig starConfig()
{
    GenicamConfig c;
    c.device = starCamera().serial();
    c.field_of_view_deg = 8.0;
    c.pixel_format = "Mono16";
    c.region = GenicamRegion{0, 0, 256, 256};
    c.exposure_ms = 10.0;
    c.gain = 1.0;
    c.frame_rate_hz = 40.0;
    c.frame_timeout_ms = 1000;
    return c;
}

// The spot in a 15 x 15 window about `near`, by the iteratively weighted centre of gravity.
std::optional<SpotMeasurement> spotNear(const Frame &f, double x_px, double y_px)
{
    const int x0 = static_cast<int>(std::lround(x_px)) - 7;
    const int y0 = static_cast<int>(std::lround(y_px)) - 7;
    ImageView16 view{f.pixels.data() + static_cast<std::size_t>(y0) * f.region.width + x0, 15, 15, f.region.width, x0, y0};
    return centroidWindow(view, CentroidEstimator::IterativeWeightedCog);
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

TEST(GenicamStarFake, centroidsOfTheStreamedFramesMatchTheRenderedStar)
{
    const auto clock = std::make_shared<test::WallClock>();
    const auto sensor = openGenicamSensor(starConfig(), clock);
    const test::FakeStar truth{130.37, 97.81, 2.0e6};
    starCamera().setStar(truth);
    double sum_dx = 0.0, sum_dy = 0.0;
    constexpr int kFrames = 8;
    for (int i = 0; i < kFrames; ++i) {
        const Frame f = sensor->captureFull();
        const std::optional<SpotMeasurement> spot = spotNear(f, truth.x_px, truth.y_px);
        ASSERT_TRUE(spot.has_value()) << "no star in frame " << f.sequence;
        EXPECT_NEAR(spot->x_px, truth.x_px, 0.05);
        EXPECT_NEAR(spot->y_px, truth.y_px, 0.05);
        sum_dx += spot->x_px - truth.x_px;
        sum_dy += spot->y_px - truth.y_px;
    }
    EXPECT_NEAR(sum_dx / kFrames, 0.0, 0.02);
    EXPECT_NEAR(sum_dy / kFrames, 0.0, 0.02);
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
