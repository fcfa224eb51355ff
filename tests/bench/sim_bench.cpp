#include "hal/sim/sim_bench.h"

#include <benchmark/benchmark.h>

namespace starbench::hal::sim {
namespace {

void BM_SimWindowedCapture32x32(benchmark::State &state)
{
    Bench bench = makeSimulatedBench({});
    for (auto _ : state)
        benchmark::DoNotOptimize(bench.star_sensor->captureWindow({1008, 1008, 32, 32}));
}
BENCHMARK(BM_SimWindowedCapture32x32)->Unit(benchmark::kMicrosecond);

void BM_SimFullFrame2048(benchmark::State &state)
{
    Bench bench = makeSimulatedBench({});
    for (auto _ : state)
        benchmark::DoNotOptimize(bench.star_sensor->captureFull());
}
BENCHMARK(BM_SimFullFrame2048)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace starbench::hal::sim
