// Round trips of the remote star sensor over loopback against a starbench-simd this
// program starts: a 32 x 32 window and a full frame. The simulated exposure is set to
// its minimum so that the figures are the link's and the renderer's, not the exposure's.
#include "remote_simd.h"

#include <benchmark/benchmark.h>

namespace {

using starbench::testing_support::RemoteSimd;

RemoteSimd &sharedSimd()
{
    static RemoteSimd simd;
    return simd;
}

void windowCapture32(benchmark::State &state)
{
    auto sensor = sharedSimd().sensor(5000);
    sensor->setExposure(0.01);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const starbench::hal::Frame f = sensor->captureWindow({1000, 1000, 32, 32});
        bytes += 2 * f.pixels.size();
        benchmark::DoNotOptimize(f.pixels.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(windowCapture32)->Unit(benchmark::kMicrosecond);

void fullFrameCapture(benchmark::State &state)
{
    auto sensor = sharedSimd().sensor(10000);
    sensor->setExposure(0.01);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const starbench::hal::Frame f = sensor->captureFull();
        bytes += 2 * f.pixels.size();
        benchmark::DoNotOptimize(f.pixels.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(fullFrameCapture)->Unit(benchmark::kMillisecond);

// The link alone: a request without a capture.
void temperatureRoundTrip(benchmark::State &state)
{
    auto sensor = sharedSimd().sensor(5000);
    for (auto _ : state)
        benchmark::DoNotOptimize(sensor->temperatureC());
}
BENCHMARK(temperatureRoundTrip)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
