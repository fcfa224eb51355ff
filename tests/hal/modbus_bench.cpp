// Modbus link benchmarks against a starbench-simd on loopback (not run by ctest):
//   build/<preset>/bin/hal_modbus_bench [--benchmark_filter=REGEX]
// The round trip of one position read, a command with its acknowledgement, the cached
// status the caller sees, and the polling rate one link sustains (alone, and three at once);
// over Modbus TCP, and the read and the polling also over Modbus RTU on simd's serial line
// (a pseudo-terminal: no baud-rate limit, so this is the software's cost, not a wire's).
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/modbus_transport.h"
#include "modbus_simd_process.h"

#include <benchmark/benchmark.h>
#include <thread>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;

testing_support::SimdProcess &simd()
{
    static testing_support::SimdProcess process({"--rtu"});
    return process;
}

LinkConfig turntableLink(bool serial) { return serial ? simd().serialLink(1) : simd().link(1); }

// Arg 0: Modbus TCP; 1: Modbus RTU.
void BM_PositionReadRoundTrip(benchmark::State &state)
{
    ModbusTransport transport(turntableLink(state.range(0) == 1));
    transport.connect();
    for (auto _ : state)
        benchmark::DoNotOptimize(transport.readRegisters(Table::Input, 0, 7));  // the turntable's poll
}
BENCHMARK(BM_PositionReadRoundTrip)->ArgName("rtu")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CommandWithAcknowledgement(benchmark::State &state)
{
    auto table = makeModbusTurntable(simd().link(1), loadRegisterMap("turntable-sim"));
    for (auto _ : state)
        table->stop();  // the write, then the poll that shows its effect
}
BENCHMARK(BM_CommandWithAcknowledgement)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CachedStatus(benchmark::State &state)
{
    auto table = makeModbusTurntable(simd().link(1), loadRegisterMap("turntable-sim"));
    for (auto _ : state)
        benchmark::DoNotOptimize(table->status());
}
BENCHMARK(BM_CachedStatus);

// Polls per second of `links` turntable links polling as fast as they can, per link. A
// serial line carries one link (a second master on it would collide): RTU runs with 1.
void BM_SustainedPollRate(benchmark::State &state)
{
    LinkConfig link = turntableLink(state.range(1) == 1);
    link.poll_rate_hz = 10000.0;  // the most a link asks for: far above what a round trip allows
    std::vector<std::unique_ptr<ModbusTurntable>> tables;
    for (int i = 0; i < state.range(0); ++i)
        tables.push_back(makeModbusTurntable(link, loadRegisterMap("turntable-sim")));
    std::uint64_t polls = 0;
    for (auto _ : state) {
        const std::uint64_t before = tables[0]->linkHealth().polls;
        std::this_thread::sleep_for(200ms);
        polls += tables[0]->linkHealth().polls - before;
    }
    state.counters["polls_per_s_per_link"] = benchmark::Counter(static_cast<double>(polls), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SustainedPollRate)->ArgNames({"links", "rtu"})->Args({1, 0})->Args({3, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

} // namespace
} // namespace starbench::hal::modbus

BENCHMARK_MAIN();
