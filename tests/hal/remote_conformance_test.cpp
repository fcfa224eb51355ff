// The star sensor conformance suites against RemoteStarSensor, talking the star-sensor
// protocol to a starbench-simd process this program starts on free ports. The attitude
// suite needs the star simulator of the same world: simd's, over Modbus TCP. Real time.
#include "hal/conformance/star_sensor_conformance.h"
#include "hal/modbus/modbus_backends.h"
#include "remote_simd.h"

#include <stdexcept>

namespace starbench::hal::conformance {
namespace {

using testing_support::RemoteSimd;

// One simd for the whole program, reset to a fresh world before every bench.
RemoteSimd &sharedSimd()
{
    static RemoteSimd simd;
    return simd;
}

BenchFactory remoteFactory(bool with_star_simulator)
{
    return {"RemoteSimd", [with_star_simulator] {
                RemoteSimd &simd = sharedSimd();
                if (simd.process().control("reset") != "ok")
                    throw std::runtime_error("starbench-simd did not reset");
                Bench bench;
                bench.description = "remote star sensor on starbench-simd";
                bench.clock = modbus::makeRealTimeClock();
                // Full frames are rendered in simd: generous on a loaded machine.
                remote::RemoteSensorConfig link = testing_support::remoteLink(simd.sensorPort(), 15000);
                link.clock = bench.clock;
                bench.star_sensor = remote::makeRemoteStarSensor(link);
                if (with_star_simulator)
                    bench.star_simulator = modbus::makeModbusStarSimulator(simd.process().link(2),
                                                                           modbus::loadRegisterMap("star-simulator-sim"));
                return bench;
            }};
}

INSTANTIATE_TEST_SUITE_P(Remote, StarSensorConformance, testing::Values(remoteFactory(false)), factoryName);
INSTANTIATE_TEST_SUITE_P(Remote, StarSensorAttitudeConformance, testing::Values(remoteFactory(true)), factoryName);

} // namespace
} // namespace starbench::hal::conformance
