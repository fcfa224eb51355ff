// The simulated star lands where the configured optics (principal point, distortion) and
// the sensor's mounting on the table put it, and the centroid follows it there.
#include "core/geometry/turntable_kinematics.h"
#include "core/spots/window_centroid.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_devices.h"
#include "hal/sim/sim_world.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

struct Seen {
    double truth_x_px, truth_y_px, centroid_x_px, centroid_y_px;
};

Seen starAt(const SimConfig &config, double rotation_deg, double tilt_deg)
{
    Bench bench = makeSimulatedBench(config);
    bench.turntable->moveTo({rotation_deg, tilt_deg});
    bench.turntable->waitUntilStopped(std::chrono::seconds(20));
    auto &sensor = dynamic_cast<SimStarSensor &>(*bench.star_sensor);
    sensor.captureWindow({0, 0, 4, 4});  // learn where the star is
    const int x0 = static_cast<int>(std::lround(sensor.lastTruth().star_x_px)) - 10;
    const int y0 = static_cast<int>(std::lround(sensor.lastTruth().star_y_px)) - 10;
    const Frame f = sensor.captureWindow({x0, y0, 21, 21});
    const auto spot = centroidThresholdedCog({f.pixels.data(), 21, 21, 21, x0, y0});
    return {sensor.lastTruth().star_x_px, sensor.lastTruth().star_y_px, spot ? spot->x_px : NAN,
            spot ? spot->y_px : NAN};
}

SimConfig quiet()
{
    SimConfig c;
    c.turntable.jitter_rms_arcsec = 0.0;
    c.turntable.settle_amplitude_arcsec = 0.0;
    c.turntable.wander_rms_arcsec = 0.0;
    c.star_magnitude = 3.0;
    return c;
}

TEST(SimGeometry, radialDistortionPushesACornerStarOutwardsAsTheCameraModelSays)
{
    SimConfig c = quiet();
    c.optics.distortion_k1 = 0.01;
    const Seen pinhole = starAt(quiet(), 8.0, 8.0);
    const Seen distorted = starAt(c, 8.0, 8.0);
    CameraConfig camera;
    camera.distortion.k1 = 0.01;
    const auto expected = CameraModel::fromConfig(camera).project(
        starDirectionInSensor({Angle::degrees(8.0), Angle::degrees(8.0)}));
    ASSERT_TRUE(expected);
    EXPECT_NEAR(distorted.truth_x_px, expected->x(), 1e-6);
    EXPECT_NEAR(distorted.truth_y_px, expected->y(), 1e-6);
    EXPECT_GT(distorted.truth_x_px - pinhole.truth_x_px, 0.3);  // outwards, towards +x
    EXPECT_GT(distorted.truth_y_px - pinhole.truth_y_px, 0.3);
    EXPECT_NEAR(distorted.centroid_x_px, distorted.truth_x_px, 0.05);
    EXPECT_NEAR(distorted.centroid_y_px, distorted.truth_y_px, 0.05);
}

TEST(SimGeometry, principalPointOffsetShiftsTheBoresightStar)
{
    SimConfig c = quiet();
    c.optics.principal_offset_x_px = 3.25;
    c.optics.principal_offset_y_px = -1.5;
    const Seen s = starAt(c, 0.0, 0.0);
    EXPECT_NEAR(s.truth_x_px, 1023.5 + 3.25, 1e-9);
    EXPECT_NEAR(s.truth_y_px, 1023.5 - 1.5, 1e-9);
    EXPECT_NEAR(s.centroid_x_px, s.truth_x_px, 0.05);
}

TEST(SimGeometry, mountingMisalignmentMovesTheStarByItsAngle)
{
    SimConfig c = quiet();
    c.mounting.about_y_arcsec = 60.0;  // turns the sensor about Y: the star moves along x
    const Seen aligned = starAt(quiet(), 0.0, 0.0);
    const Seen tilted = starAt(c, 0.0, 0.0);
    const double f_px = 1024.0 / std::tan(10.0 * std::numbers::pi / 180.0);
    const double expected_px = f_px * std::tan(60.0 / 3600.0 * std::numbers::pi / 180.0);
    EXPECT_NEAR(std::fabs(tilted.truth_x_px - aligned.truth_x_px), expected_px, 1e-6);
    EXPECT_NEAR(tilted.truth_y_px, aligned.truth_y_px, 1e-9);
}

} // namespace
} // namespace starbench::hal::sim
