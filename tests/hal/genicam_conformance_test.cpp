// The star-sensor conformance suite against Aravis's stock GigE Vision fake camera
// process (arv-fake-gv-camera-0.8 -i 127.0.0.1), started once for the program and killed
// at its end. The attitude suite does not apply: a camera has no attitude output.
#include "genicam_fake.h"
#include "hal/camera/genicam_star_sensor.h"
#include "hal/conformance/star_sensor_conformance.h"

#include <memory>

namespace starbench::hal {
namespace conformance {
namespace {

test::FakeCameraProcess &sharedProcess()
{
    static test::FakeCameraProcess process(test::fakeSerial("C"));
    return process;
}

BenchFactory genicamFactory()
{
    BenchFactory factory{"GenicamFakeProcess", [] {
                             Bench bench;
                             bench.description = "stock Aravis fake camera on 127.0.0.1";
                             bench.clock = std::make_shared<test::WallClock>();
                             bench.star_sensor = openGenicamSensor(test::stockFakeConfig(sharedProcess().serial()), bench.clock);
                             return bench;
                         }};
    factory.sensor_settings_adjustable = true;
    return factory;
}

INSTANTIATE_TEST_SUITE_P(Genicam, StarSensorConformance, testing::Values(genicamFactory()), factoryName);

} // namespace
// A camera has no attitude output (genicam_process_test.cpp checks that it says so).
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StarSensorAttitudeConformance);
} // namespace conformance

} // namespace starbench::hal
