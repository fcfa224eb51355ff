#include "hal/sim/sim_bench.h"

#include <benchmark/benchmark.h>
#include <cmath>

namespace starbench::hal::sim {
namespace {

// A windowed capture with every noise source on (shot, read, dark, PRNU, DSNU, hot pixels).
void BM_SimWindowedCapture32x32(benchmark::State &state)
{
    Bench bench = makeSimulatedBench({});
    for (auto _ : state)
        benchmark::DoNotOptimize(bench.star_sensor->captureWindow({1008, 1008, 32, 32}));
}
BENCHMARK(BM_SimWindowedCapture32x32)->Unit(benchmark::kMicrosecond);

// A full 2048 x 2048 frame. The simulated sensor presents one star per frame (the
// collimator's); the benchmark therefore times 20 frames with the star at 20 places, and
// reports per frame.
void BM_SimFullFrame2048(benchmark::State &state)
{
    Bench bench = makeSimulatedBench({});
    int i = 0;
    for (auto _ : state) {
        bench.turntable->moveTo({-8.0 + 0.8 * (i % 20), 6.0 - 0.6 * (i % 20)});
        bench.turntable->waitUntilStopped(std::chrono::seconds(10));
        benchmark::DoNotOptimize(bench.star_sensor->captureFull());
        ++i;
    }
}
BENCHMARK(BM_SimFullFrame2048)->Unit(benchmark::kMillisecond);

// 100 000 windowed captures on the virtual clock, with a turntable move every 20 captures
// (the LSFE pattern: 5000 positions x 20).
void BM_SimLsfeCampaign100kCaptures(benchmark::State &state)
{
    for (auto _ : state) {
        Bench bench = makeSimulatedBench({});
        for (int p = 0; p < 5000; ++p) {
            const double a = -7.0 + 14.0 * std::fmod(p * 0.618034, 1.0);
            const double b = -7.0 + 14.0 * std::fmod(p * 0.414214, 1.0);
            bench.turntable->moveTo({a, b});
            bench.turntable->waitUntilStopped(std::chrono::seconds(60));
            for (int k = 0; k < 20; ++k)
                benchmark::DoNotOptimize(bench.star_sensor->captureWindow({1000, 1000, 16, 16}));
        }
    }
}
BENCHMARK(BM_SimLsfeCampaign100kCaptures)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
} // namespace starbench::hal::sim
