// The longer Monte Carlo sweep of the 95 % intervals' coverage (TE, HSFE, LSFE X, Y and
// total): the same cases as tests/core/analysis/interval_coverage_test.cpp with more draws
// and more conditions. Each benchmark runs once and reports the coverage as counters:
//   build/ci/bin/starbench_bench --benchmark_filter=Coverage
#include "../core/analysis/interval_coverage.h"

#include <benchmark/benchmark.h>

namespace starbench {
namespace {

constexpr int kDraws = 2000;

// Coverage of the new and of the former interval, per axis, as the benchmark's counters.
void countCoverage(benchmark::State &state, const coverage::AxisCoverage &r)
{
    state.counters["cover_x"] = r.x();
    state.counters["cover_y"] = r.y();
    state.counters["former_x"] = r.formerX();
    state.counters["former_y"] = r.formerY();
}

void BM_CoverageTe(benchmark::State &state)
{
    coverage::TeCase c;
    c.positions = static_cast<int>(state.range(0));
    c.samples = static_cast<int>(state.range(1));
    c.spread = static_cast<double>(state.range(2)) / 100.0;
    coverage::AxisCoverage r;
    for (auto _ : state)
        r = coverage::teCoverage(c, kDraws, 11);
    countCoverage(state, r);
}
// positions, samples, spread (% of sigma)
BENCHMARK(BM_CoverageTe)->Args({100, 50, 30})->Args({100, 500, 30})->Args({100, 50, 0})->Args({20, 30, 50})
    ->Args({10, 30, 0})->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_CoverageHsfe(benchmark::State &state)
{
    coverage::HsfeCase c;
    c.amplitude_px = static_cast<double>(state.range(0)) / 1000.0;
    c.noise_px = static_cast<double>(state.range(1)) / 1000.0;
    coverage::AxisCoverage r;
    for (auto _ : state)
        r = coverage::hsfeCoverage(c, kDraws / 2, 12);
    countCoverage(state, r);
}
// S-curve amplitude, noise (milli-pixels)
BENCHMARK(BM_CoverageHsfe)->Args({20, 5})->Args({20, 1})->Args({5, 10})->Args({0, 5})->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_CoverageLsfe(benchmark::State &state)
{
    coverage::LsfeCase c;
    c.positions = static_cast<int>(state.range(0));
    c.samples = static_cast<int>(state.range(1));
    c.noise_px = static_cast<double>(state.range(2)) / 1000.0;
    coverage::LsfeCoverage r;
    for (auto _ : state)
        r = coverage::lsfeCoverage(c, static_cast<int>(state.range(3)), 13);
    state.counters["cover_x"] = r.x();
    state.counters["cover_y"] = r.y();
    state.counters["cover_total"] = r.total();
    state.counters["former_x"] = r.formerX();
    state.counters["former_total"] = r.formerTotal();
    state.counters["truth_x"] = r.truth_x;
    state.counters["truth_total"] = r.truth_total;
}
// positions, samples, noise (milli-pixels), draws
BENCHMARK(BM_CoverageLsfe)->Args({500, 5, 20, 1000})->Args({2000, 20, 20, 500})->Args({5000, 20, 20, 200})
    ->Args({500, 5, 60, 1000})->Iterations(1)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace starbench
