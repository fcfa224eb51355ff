// The star sensor conformance suite against CameraStarSensor on an image sequence: every
// detector case. The attitude suite is not run: a camera has no attitude output
// (camera_star_sensor_test.cpp checks that it says so). A sequence cannot change its
// exposure or gain, so the suite expects those changes refused.
#include "camera_fixture.h"
#include "hal/camera/camera_star_sensor.h"
#include "hal/conformance/star_sensor_conformance.h"

namespace starbench::hal::conformance {
namespace {

// One folder of frames for the whole program; each bench opens it afresh.
const test::CameraFrames &sharedFrames()
{
    static const test::CameraFrames frames;
    return frames;
}

BenchFactory cameraFactory()
{
    BenchFactory factory{"CameraImageSequence", [] {
                             static const bool written = [] {
                                 sharedFrames().write16("frame", 8);
                                 return true;
                             }();
                             (void)written;
                             CameraConfig c;
                             c.source = sharedFrames().pattern("frame");
                             c.api = CameraApi::Images;
                             c.field_of_view_deg = 20.0;
                             c.exposure_ms = 50.0;
                             Bench bench;
                             bench.description = "camera on an image sequence";
                             bench.clock = std::make_shared<test::SteadyClock>();
                             bench.star_sensor = openCameraSensor(c, bench.clock);
                             return bench;
                         }};
    factory.sensor_settings_adjustable = false;
    return factory;
}

INSTANTIATE_TEST_SUITE_P(Camera, StarSensorConformance, testing::Values(cameraFactory()), factoryName);

} // namespace

// The attitude suite does not apply to a camera (see the top of this file).
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StarSensorAttitudeConformance);

namespace {

} // namespace
} // namespace starbench::hal::conformance
