#include "core/analysis/temporal_error.h"
#include "core/spots/window_centroid.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <random>

namespace starbench {
namespace {

std::vector<std::uint16_t> spotWindow(int size)
{
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 6.7);
    std::vector<std::uint16_t> px(static_cast<std::size_t>(size * size));
    const double c = size / 2 + 0.3;
    for (int r = 0; r < size; ++r)
        for (int col = 0; col < size; ++col) {
            const double d2 = (col - c) * (col - c) + (r - c + 0.1) * (r - c + 0.1);
            px[static_cast<std::size_t>(r * size + col)] =
                static_cast<std::uint16_t>(120.0 + 1200.0 * std::exp(-d2 / (2 * 0.64)) + noise(rng));
        }
    return px;
}

void BM_ThresholdedCog15x15(benchmark::State &state)
{
    const auto px = spotWindow(15);
    const ImageView16 view{px.data(), 15, 15, 15, 0, 0};
    for (auto _ : state)
        benchmark::DoNotOptimize(centroidThresholdedCog(view));
}
BENCHMARK(BM_ThresholdedCog15x15);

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

} // namespace
} // namespace starbench
