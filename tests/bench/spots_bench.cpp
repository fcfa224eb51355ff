// Spots benchmarks: each window estimator on a 15 x 15 window, and full-frame detection
// plus centroiding of 20 stars on a 2048 x 2048 16-bit frame (one core).
#include "../core/spots/spot_simulation.h"
#include "core/spots/centroid_estimators.h"
#include "core/spots/detection.h"

#include <benchmark/benchmark.h>

namespace starbench {
namespace {

void BM_SpotsWindowCentroid15x15(benchmark::State &state)
{
    const auto estimator = static_cast<CentroidEstimator>(state.range(0));
    test::SpotSimulator sim(1);
    const auto px = sim.renderWindow(15, {7.3, 6.9, 0.8, 5000.0});
    const ImageView16 view{px.data(), 15, 15, 15, 0, 0};
    for (auto _ : state)
        benchmark::DoNotOptimize(centroidWindow(view, estimator));
    state.SetLabel(std::string(estimatorName(estimator)));
}
BENCHMARK(BM_SpotsWindowCentroid15x15)
    ->Arg(static_cast<int>(CentroidEstimator::ThresholdedCog))
    ->Arg(static_cast<int>(CentroidEstimator::SquaredCog))
    ->Arg(static_cast<int>(CentroidEstimator::IterativeWeightedCog))
    ->Arg(static_cast<int>(CentroidEstimator::GaussianFit))
    ->Unit(benchmark::kMicrosecond);

// IWC when the PSF width is known (a calibrated bench): 0 = automatic weight factor,
// 1 = fixed 1.5 sigma. Skips the width measurement (and the weight choice).
void BM_SpotsIwcKnownPsf15x15(benchmark::State &state)
{
    test::SpotSimulator sim(1);
    const auto px = sim.renderWindow(15, {7.3, 6.9, 0.8, 5000.0});
    const ImageView16 view{px.data(), 15, 15, 15, 0, 0};
    EstimatorOptions options;
    options.psf_sigma_px = 0.8;
    options.iwc_weight_factor = state.range(0) ? 1.5 : 0.0;
    for (auto _ : state)
        benchmark::DoNotOptimize(centroidWindow(view, CentroidEstimator::IterativeWeightedCog, options));
    state.SetLabel(state.range(0) ? "fixed 1.5 sigma weight" : "automatic weight");
}
BENCHMARK(BM_SpotsIwcKnownPsf15x15)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_SpotsDetectFullFrame2048(benchmark::State &state)
{
    const auto estimator = static_cast<CentroidEstimator>(state.range(0));
    test::SpotSimulator sim(2);
    std::vector<test::StarTruth> stars;
    for (int i = 0; i < 20; ++i)
        stars.push_back({100.0 + 90.0 * i + sim.uniform(0.0, 1.0), 100.0 + 91.0 * ((i * 7) % 20) + sim.uniform(0.0, 1.0),
                         0.8, 1000.0 * std::pow(40.0, sim.uniform(0.0, 1.0))});
    const auto px = sim.renderFrame(2048, 2048, stars, {{10, 20}, {1500, 700}, {900, 1900}}, 3000);
    const ImageView16 frame{px.data(), 2048, 2048, 2048, 0, 0};
    DetectionOptions options;
    options.estimator = estimator;
    std::size_t found = 0;
    for (auto _ : state) {
        const DetectionResult result = detectSpots(frame, options);
        found = result.spots.size();
        benchmark::DoNotOptimize(result.spots.data());
    }
    state.counters["stars"] = static_cast<double>(found);
    state.SetLabel(std::string(estimatorName(estimator)));
}
BENCHMARK(BM_SpotsDetectFullFrame2048)
    ->Arg(static_cast<int>(CentroidEstimator::IterativeWeightedCog))
    ->Arg(static_cast<int>(CentroidEstimator::GaussianFit))
    ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace starbench
