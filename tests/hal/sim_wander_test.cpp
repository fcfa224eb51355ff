// The slow wander of the held turntable: its RMS and correlation time are the
// configured ones, it barely moves over a settle window, and it is a function of the seed.
#include "hal/sim/sim_bench.h"
#include "hal/sim/table_wander.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace starbench::hal::sim {
namespace {

constexpr double kArcsecPerDeg = 3600.0;

// The held position of one axis, in arcsec from the commanded 0, every `step_s` for `count` samples.
std::vector<double> heldRotationArcsec(const SimConfig &config, double step_s, int count)
{
    Bench bench = makeSimulatedBench(config);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        out.push_back(bench.turntable->status().position.rotation_deg * kArcsecPerDeg);
        bench.clock->sleepFor(step_s);
    }
    return out;
}

SimConfig wanderingTable(std::uint64_t seed)
{
    SimConfig c = idealConfig();  // no jitter or ringing: the position is the wander alone
    c.turntable.wander_rms_arcsec = 0.05;
    c.turntable.wander_correlation_time_s = 60.0;
    c.seed = seed;
    return c;
}

double rmsOf(const std::vector<double> &v)
{
    double sum_sq = 0.0;
    for (double x : v)
        sum_sq += x * x;
    return std::sqrt(sum_sq / static_cast<double>(v.size()));
}

// RMS of x(t + lag) - x(t) over the record.
double rmsIncrement(const std::vector<double> &v, std::size_t lag)
{
    double sum_sq = 0.0;
    for (std::size_t i = 0; i + lag < v.size(); ++i)
        sum_sq += (v[i + lag] - v[i]) * (v[i + lag] - v[i]);
    return std::sqrt(sum_sq / static_cast<double>(v.size() - lag));
}

TEST(SimWander, longHoldWandersByTheConfiguredRmsWithItsCorrelationTime)
{
    // 100 correlation times, sampled every 5 s; over three seeds to average the
    // realisation-to-realisation spread of a finite record (about 10 % each).
    double rms_sum = 0.0;
    double lag_tau_sum = 0.0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const std::vector<double> x = heldRotationArcsec(wanderingTable(seed), 5.0, 1200);
        rms_sum += rmsOf(x);
        lag_tau_sum += rmsIncrement(x, 12);  // 60 s
    }
    const double rms = rms_sum / 3.0;
    // Ornstein-Uhlenbeck: the increment over one correlation time has RMS
    // sigma * sqrt(2 (1 - 1/e)) = 1.124 sigma.
    const double increment_tau = lag_tau_sum / 3.0;
    EXPECT_NEAR(rms, 0.05, 0.01) << "RMS " << rms << " arcsec";
    EXPECT_NEAR(increment_tau / rms, 1.124, 0.2) << "increment over tau " << increment_tau << " arcsec";
}

TEST(SimWander, settleWindowSeesFarLessThanTheStabilityThreshold)
{
    // 0.2 s steps for 600 s: what a 0.2 s settle window sees move.
    const std::vector<double> x = heldRotationArcsec(wanderingTable(1), 0.2, 3000);
    double largest = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
        largest = std::max(largest, std::fabs(x[i] - x[i - 1]));
    // At most sigma * sqrt(2 * 0.2 / 60) = 0.004 arcsec RMS (less: the wander has no
    // power above 50 / tau); the stability criterion is 0.3 arcsec.
    EXPECT_LT(rmsIncrement(x, 1), 0.005);
    EXPECT_LT(largest, 0.02) << largest;
}

TEST(SimWander, isAFunctionOfTheSeedAndOffWhenItsRmsIsZero)
{
    const std::vector<double> a = heldRotationArcsec(wanderingTable(5), 10.0, 50);
    const std::vector<double> b = heldRotationArcsec(wanderingTable(5), 10.0, 50);
    const std::vector<double> other = heldRotationArcsec(wanderingTable(6), 10.0, 50);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, other);
    SimConfig still = wanderingTable(5);
    still.turntable.wander_rms_arcsec = 0.0;
    EXPECT_EQ(rmsOf(heldRotationArcsec(still, 10.0, 50)), 0.0);
    // The tilt wanders independently of the rotation.
    const TableWander w(0.05, 60.0, 5);
    EXPECT_NE(w.rotationOffsetDeg(100.0), w.tiltOffsetDeg(100.0));
}

TEST(SimWander, badParametersAreRefused)
{
    EXPECT_THROW(TableWander(-0.1, 60.0, 1), std::invalid_argument);
    EXPECT_THROW(TableWander(0.05, 0.0, 1), std::invalid_argument);
    EXPECT_THROW(TableWander(std::nan(""), 60.0, 1), std::invalid_argument);
}

} // namespace
} // namespace starbench::hal::sim
