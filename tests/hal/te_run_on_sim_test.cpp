// The single-star temporal-error measurement run end to end on the simulated bench.
#include "core/measure/single_star_te_run.h"
#include "hal/sim/sim_bench.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

SingleStarTeRunConfig smallRun()
{
    SingleStarTeRunConfig c;
    c.position_count = 6;
    c.captures_per_position = 40;
    return c;
}

TEST(SingleStarTeOnSim, noiselessBenchMeasuresNoTemporalError)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(hal::sim::idealConfig());
    const auto r = runSingleStarTemporalError(*bench.turntable, *bench.star_sensor, smallRun());
    // Every capture is the same frame: the spread is exactly zero.
    EXPECT_LT(r.temporal_error.three_sigma.x.inArcseconds(), 1e-9);
    EXPECT_LT(r.temporal_error.three_sigma.y.inArcseconds(), 1e-9);
}

TEST(SingleStarTeOnSim, noisyBenchGivesSubArcsecondTemporalErrorThatFallsWithFlux)
{
    hal::Bench faint = hal::sim::makeSimulatedBench({});
    const auto r_faint = runSingleStarTemporalError(*faint.turntable, *faint.star_sensor, smallRun());
    hal::Bench bright = hal::sim::makeSimulatedBench({});
    bright.star_simulator->setMagnitude(6.0 - 2.5 * std::log10(4.0));  // four times the flux
    const auto r_bright = runSingleStarTemporalError(*bright.turntable, *bright.star_sensor, smallRun());

    const double te_faint = r_faint.temporal_error.three_sigma.x.inArcseconds();
    const double te_bright = r_bright.temporal_error.three_sigma.x.inArcseconds();
    EXPECT_GT(te_faint, 0.1);
    EXPECT_LT(te_faint, 3.0);
    // sigma^2 = shot term (falls as 1/flux) + background term (falls as 1/flux^2):
    // four times the flux divides sigma by between 2 and 4.
    EXPECT_GT(te_faint / te_bright, 1.8);
    EXPECT_LT(te_faint / te_bright, 4.0);
    EXPECT_EQ(r_faint.positions.size(), 6u);
    for (const auto &p : r_faint.positions) {
        EXPECT_EQ(p.centroids.size() + static_cast<std::size_t>(p.lost_captures), 40u);
        ASSERT_FALSE(p.centroids.empty());
        EXPECT_NEAR(p.centroids.front().x_px, p.expected_x_px, 0.5);
        EXPECT_NEAR(p.centroids.front().y_px, p.expected_y_px, 0.5);
    }
}

TEST(SingleStarTeOnSim, starSwitchedOffIsAClearError)
{
    hal::Bench bench = hal::sim::makeSimulatedBench({});
    bench.star_simulator->setStarOn(false);
    try {
        runSingleStarTemporalError(*bench.turntable, *bench.star_sensor, smallRun());
        FAIL() << "a run without a star succeeded";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("no star found at position 0"), std::string::npos) << e.what();
    }
}

TEST(SingleStarTeOnSim, badConfigurationIsRejected)
{
    hal::Bench bench = hal::sim::makeSimulatedBench({});
    SingleStarTeRunConfig c = smallRun();
    c.captures_per_position = 1;
    EXPECT_THROW(runSingleStarTemporalError(*bench.turntable, *bench.star_sensor, c), std::invalid_argument);
    c = smallRun();
    c.field_fraction = 1.5;
    EXPECT_THROW(runSingleStarTemporalError(*bench.turntable, *bench.star_sensor, c), std::invalid_argument);
}

} // namespace
} // namespace starbench
