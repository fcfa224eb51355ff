// The turntable, star simulator and environment monitor conformance suites against the
// Modbus backends, talking to a starbench-simd process this program starts on a free
// port: over Modbus TCP, and over Modbus RTU on simd's serial lines (--rtu: one
// pseudo-terminal per instrument, as a USB-serial adapter per instrument would give).
// The bench is real time: the clock is the wall clock and every move really takes its
// time. Each bench holds only the device its suite tests.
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
    static SimdProcess simd({"--rtu"});
    return simd;
}

enum class Transport { Tcp, Rtu };

// A bench on a freshly reset simd, with the one device `add` puts on it over `transport`.
BenchFactory modbusFactory(Transport transport,
                           std::function<void(Bench &, const modbus::LinkConfig &)> add, int unit_id)
{
    const bool rtu = transport == Transport::Rtu;
    return {rtu ? "ModbusRtu" : "ModbusTcp", [add, unit_id, rtu] {
                SimdProcess &simd = sharedSimd();
                if (simd.control("reset") != "ok")
                    throw std::runtime_error("starbench-simd did not reset");
                Bench bench;
                bench.description = rtu ? "Modbus RTU device on a serial line of starbench-simd"
                                        : "Modbus TCP device on starbench-simd";
                bench.clock = modbus::makeRealTimeClock();
                add(bench, rtu ? simd.serialLink(unit_id) : simd.link(unit_id));
                return bench;
            }};
}

void addTurntable(Bench &b, const modbus::LinkConfig &link)
{
    b.turntable = modbus::makeModbusTurntable(link, modbus::loadRegisterMap("turntable-sim"));
}

void addStarSimulator(Bench &b, const modbus::LinkConfig &link)
{
    b.star_simulator = modbus::makeModbusStarSimulator(link, modbus::loadRegisterMap("star-simulator-sim"));
}

void addEnvironment(Bench &b, const modbus::LinkConfig &link)
{
    b.environment = modbus::makeModbusEnvironmentMonitor(link, modbus::loadRegisterMap("environment-sim"), b.clock);
}

INSTANTIATE_TEST_SUITE_P(Modbus, TurntableConformance,
                         testing::Values(modbusFactory(Transport::Tcp, addTurntable, 1),
                                         modbusFactory(Transport::Rtu, addTurntable, 1)),
                         factoryName);

INSTANTIATE_TEST_SUITE_P(Modbus, StarSimulatorConformance,
                         testing::Values(modbusFactory(Transport::Tcp, addStarSimulator, 2),
                                         modbusFactory(Transport::Rtu, addStarSimulator, 2)),
                         factoryName);

INSTANTIATE_TEST_SUITE_P(Modbus, EnvironmentMonitorConformance,
                         testing::Values(modbusFactory(Transport::Tcp, addEnvironment, 3),
                                         modbusFactory(Transport::Rtu, addEnvironment, 3)),
                         factoryName);

} // namespace
} // namespace starbench::hal::conformance
