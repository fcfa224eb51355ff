#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/spot_renderer.h"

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

// A full 2048 x 2048 frame with 20 stars in view (default profile: shot, read and dark
// noise, PRNU, DSNU, hot pixels), straight through the detector renderer; the stars move
// by a fraction of a pixel between frames.
void BM_SimFullFrame2048With20Stars(benchmark::State &state)
{
    const SimConfig config;
    const SpotRenderer renderer(config.detector, config.spot, config.optics.width_px, config.optics.height_px, 1);
    ExposureScene scene;
    scene.exposure_s = 0.1;
    const double photons = 5000.0 / config.detector.quantum_efficiency;  // a magnitude-6 star
    for (int s = 0; s < 20; ++s)
        scene.stars.push_back({100.0 + 97.3 * s, 1900.0 - 89.1 * s, photons});
    const AliasTable background = makeBackgroundTable(renderer.backgroundLevel(scene));
    Xoshiro256pp rng(7);
    std::vector<std::uint16_t> pixels;
    const PixelWindow full{0, 0, config.optics.width_px, config.optics.height_px};
    for (auto _ : state) {
        for (ExposureScene::Star &star : scene.stars)
            star.x_px += 0.137;
        renderer.render(scene, full, background, pixels, rng);
        benchmark::DoNotOptimize(pixels.data());
    }
}
BENCHMARK(BM_SimFullFrame2048With20Stars)->Unit(benchmark::kMillisecond);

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
