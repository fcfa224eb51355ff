// The turntable conformance suite against ModbusTurntable, talking Modbus TCP to a
// starbench-simd process this program starts on a free port. The bench is real time:
// the clock is the wall clock and every move really takes its time.
#include "hal/conformance/turntable_conformance.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

namespace starbench::hal::conformance {
namespace {

using testing_support::SimdProcess;

// One simd for the whole program, reset to a fresh world before every bench.
SimdProcess &sharedSimd()
{
    static SimdProcess simd;
    return simd;
}

BenchFactory modbusFactory()
{
    return {"ModbusTcp", [] {
                SimdProcess &simd = sharedSimd();
                if (simd.control("reset") != "ok")
                    throw std::runtime_error("starbench-simd did not reset");
                Bench bench;
                bench.description = "Modbus TCP turntable on starbench-simd";
                bench.turntable = modbus::makeModbusTurntable(simd.link(1), modbus::loadRegisterMap("turntable-sim"));
                bench.clock = modbus::makeRealTimeClock();
                return bench;
            }};
}

INSTANTIATE_TEST_SUITE_P(Modbus, TurntableConformance, testing::Values(modbusFactory()), factoryName);

} // namespace
} // namespace starbench::hal::conformance
