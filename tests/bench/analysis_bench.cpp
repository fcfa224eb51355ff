#include "core/analysis/hsfe.h"
#include "core/analysis/lsfe.h"
#include "core/analysis/temporal_error.h"

// The synthetic grid of the LSFE tests (seeded, with known truth).
#include "../core/analysis/spatial_synthetic.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <random>

namespace starbench {
namespace {

void BM_TemporalErrorAnalysis100x500(benchmark::State &state)
{
    std::mt19937_64 rng(2);
    std::normal_distribution<double> n(0.0, 0.005);
    std::vector<std::vector<CentroidSample>> positions(100);
    for (auto &p : positions)
        for (int i = 0; i < 500; ++i)
            p.push_back({1000.0 + n(rng), 1000.0 + n(rng)});
    const PixelScale scale = PixelScale::fromFieldOfView(Angle::degrees(20.0), 2048);
    for (auto _ : state)
        benchmark::DoNotOptimize(temporalErrorFromPositions(positions, scale));
}
BENCHMARK(BM_TemporalErrorAnalysis100x500)->Unit(benchmark::kMicrosecond);

// The LSFE analysis of the method's grid, N = 5000 positions x M = 20 centroids, with
// the camera estimation on (target <= 50 ms): a misaligned camera with a smooth
// distortion and 0.02 px centroid noise.
void BM_LsfeAnalysis5000x20(benchmark::State &state)
{
    PinholeCamera truth = synthetic::nominalPinhole();
    truth.focal_length_px *= 1.002;
    truth.mounting_rotation_rad = Eigen::Vector3d::Constant(Angle::arcseconds(30.0).inRadians());
    const auto grid = synthetic::makeGrid(5000, 20, truth, {0.1, 0.03}, 0.02, 3);
    const LsfeInstrument instrument{synthetic::kNominalCamera, synthetic::kScale};
    for (auto _ : state)
        benchmark::DoNotOptimize(analyseLsfe(grid.positions, instrument));
}
BENCHMARK(BM_LsfeAnalysis5000x20)->Unit(benchmark::kMillisecond);

// The HSFE of the method's six routes, 320 steps of 10" each, with an S-curve.
void BM_HsfeSixRoutes320Steps(benchmark::State &state)
{
    std::mt19937_64 rng(4);
    synthetic::SyntheticRouteSpec spec;
    spec.noise_px = 0.002;
    const auto routes = synthetic::makeSixRoutes(spec, rng);
    for (auto _ : state)
        benchmark::DoNotOptimize(analyseHsfe(routes, synthetic::kScale));
}
BENCHMARK(BM_HsfeSixRoutes320Steps)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace starbench
