// The conformance suites run against the simulated backends, on the virtual clock (as
// the engine's tests use them) and on the real-time clock (as the workstation does).
#include "hal/conformance/environment_conformance.h"
#include "hal/conformance/star_sensor_conformance.h"
#include "hal/conformance/star_simulator_conformance.h"
#include "hal/conformance/turntable_conformance.h"
#include "hal/sim/sim_bench.h"

namespace starbench::hal::conformance {
namespace {

BenchFactory simFactory(const char *name, sim::ClockMode clock, bool exposure_latch = false)
{
    return {name, [clock, exposure_latch] {
                sim::SimConfig c;
                c.clock = clock;
                c.turntable.exposure_latch = exposure_latch;
                c.optics.width_px = 512;  // keeps real-time full frames quick
                c.optics.height_px = 512;
                return sim::makeSimulatedBench(c);
            }};
}

const auto kSimBackends = testing::Values(simFactory("SimVirtualClock", sim::ClockMode::Virtual),
                                          simFactory("SimRealTime", sim::ClockMode::RealTime));

INSTANTIATE_TEST_SUITE_P(Sim, TurntableConformance, kSimBackends, factoryName);
// A controller that latches on the sensor's exposures.
INSTANTIATE_TEST_SUITE_P(SimLatched, TurntableConformance,
                         testing::Values(simFactory("SimLatchedVirtualClock", sim::ClockMode::Virtual, true)),
                         factoryName);
INSTANTIATE_TEST_SUITE_P(Sim, StarSensorConformance, kSimBackends, factoryName);
INSTANTIATE_TEST_SUITE_P(Sim, StarSensorAttitudeConformance, kSimBackends, factoryName);
INSTANTIATE_TEST_SUITE_P(Sim, StarSimulatorConformance, kSimBackends, factoryName);
INSTANTIATE_TEST_SUITE_P(Sim, EnvironmentMonitorConformance, kSimBackends, factoryName);

} // namespace
} // namespace starbench::hal::conformance
