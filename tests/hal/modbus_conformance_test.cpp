// The turntable, star simulator and environment monitor conformance suites against the
// Modbus backends, talking Modbus TCP to a starbench-simd process this program starts on
// a free port. The bench is real time: the clock is the wall clock and every move really
// takes its time. Each bench holds only the device its suite tests.
#include "hal/conformance/environment_conformance.h"
#include "hal/conformance/star_simulator_conformance.h"
#include "hal/conformance/turntable_conformance.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <functional>
#include <stdexcept>

namespace starbench::hal::conformance {
namespace {

using testing_support::SimdProcess;

// One simd for the whole program, reset to a fresh world before every bench.
SimdProcess &sharedSimd()
{
    static SimdProcess simd;
    return simd;
}

// A bench on a freshly reset simd, with the one device `add` puts on it.
BenchFactory modbusFactory(std::function<void(Bench &, const SimdProcess &)> add)
{
    return {"ModbusTcp", [add] {
                SimdProcess &simd = sharedSimd();
                if (simd.control("reset") != "ok")
                    throw std::runtime_error("starbench-simd did not reset");
                Bench bench;
                bench.description = "Modbus TCP device on starbench-simd";
                bench.clock = modbus::makeRealTimeClock();
                add(bench, simd);
                return bench;
            }};
}

INSTANTIATE_TEST_SUITE_P(Modbus, TurntableConformance, testing::Values(modbusFactory([](Bench &b, const SimdProcess &s) {
                             b.turntable = modbus::makeModbusTurntable(s.link(1), modbus::loadRegisterMap("turntable-sim"));
                         })),
                         factoryName);

INSTANTIATE_TEST_SUITE_P(Modbus, StarSimulatorConformance,
                         testing::Values(modbusFactory([](Bench &b, const SimdProcess &s) {
                             b.star_simulator =
                                 modbus::makeModbusStarSimulator(s.link(2), modbus::loadRegisterMap("star-simulator-sim"));
                         })),
                         factoryName);

INSTANTIATE_TEST_SUITE_P(Modbus, EnvironmentMonitorConformance,
                         testing::Values(modbusFactory([](Bench &b, const SimdProcess &s) {
                             b.environment = modbus::makeModbusEnvironmentMonitor(
                                 s.link(3), modbus::loadRegisterMap("environment-sim"), b.clock);
                         })),
                         factoryName);

} // namespace
} // namespace starbench::hal::conformance
