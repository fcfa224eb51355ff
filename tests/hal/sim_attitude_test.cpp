// The simulated sensor's attitude stream from the static 13-star pattern: right on a
// noiseless bench, at its configured rate, and with the temporal error the star
// geometry predicts on a noisy one.
#include "core/analysis/static_temporal_error.h"
#include "core/geometry/attitude.h"
#include "hal/api/device_fault.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_world.h"

#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

Eigen::Quaterniond quaternionOf(const AttitudeSample &s) { return fromScalarFirst({s.q_w, s.q_x, s.q_y, s.q_z}); }

TEST(SimAttitude, patternHasThirteenUnitStarsInsideTheField)
{
    Bench bench = makeSimulatedBench({});
    const auto stars = bench.star_simulator->catalogue();
    ASSERT_EQ(stars.size(), 13u);
    for (const CatalogueStar &s : stars) {
        EXPECT_NEAR(std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z), 1.0, 1e-12);
        EXPECT_LT(std::fabs(s.x / s.z), std::tan(10.0 * std::numbers::pi / 180.0));
    }
}

TEST(SimAttitude, noiselessBenchGivesTheTrueAttitude)
{
    SimConfig c = idealConfig();
    c.mounting.about_z_arcsec = 120.0;  // a roll the attitude must show
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(c, world);
    bench.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    bench.turntable->moveTo({0.3, -0.2});
    bench.turntable->waitUntilStopped(std::chrono::seconds(10));
    Eigen::Quaterniond truth;
    const AttitudeSample s = world->nextAttitude(&truth);
    ASSERT_TRUE(s.valid);
    EXPECT_EQ(s.star_count, 13);
    const AttitudeError e = attitudeError(quaternionOf(s), truth);
    EXPECT_LT(std::fabs(e.x.inArcseconds()), 0.1);
    EXPECT_LT(std::fabs(e.y.inArcseconds()), 0.1);
    EXPECT_LT(std::fabs(e.z.inArcseconds()), 0.5);
    // And the truth itself carries the roll and the table angles.
    const AttitudeError from_identity = attitudeError(truth, Eigen::Quaterniond::Identity());
    EXPECT_NEAR(from_identity.z.inArcseconds(), 120.0, 2.0);
}

TEST(SimAttitude, streamRunsAtItsConfiguredRate)
{
    Bench bench = makeSimulatedBench({});
    bench.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    EXPECT_DOUBLE_EQ(bench.star_sensor->attitudeRateHz(), 5.0);
    const double t0 = bench.star_sensor->nextAttitude().timestamp_s;
    const double t1 = bench.star_sensor->nextAttitude().timestamp_s;
    EXPECT_NEAR(t1 - t0, 0.2, 1e-9);
    bench.star_sensor->setAttitudeRate(2.0);
    EXPECT_NEAR(bench.star_sensor->nextAttitude().timestamp_s - t1, 0.5, 1e-9);
    EXPECT_THROW(bench.star_sensor->setAttitudeRate(0.0), DeviceFault);
}

TEST(SimAttitude, singleStarGivesNoAttitude)
{
    Bench bench = makeSimulatedBench({});
    const AttitudeSample s = bench.star_sensor->nextAttitude();
    EXPECT_FALSE(s.valid);
    EXPECT_LT(s.star_count, 2);
}

TEST(SimAttitude, staticTemporalErrorHasTheRollOfTheStarGeometry)
{
    Bench bench = makeSimulatedBench({});
    bench.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    std::vector<double> t;
    std::vector<Eigen::Quaterniond> q;
    for (int i = 0; i < 600; ++i) {  // two minutes at 5 Hz
        const AttitudeSample s = bench.star_sensor->nextAttitude();
        ASSERT_TRUE(s.valid);
        ASSERT_EQ(s.star_count, 13);
        t.push_back(s.timestamp_s);
        q.push_back(quaternionOf(s));
    }
    const StaticTemporalError te = staticTemporalErrorFromAttitudes(t, q);
    const double x = te.x.three_sigma.three_sigma.inArcseconds();
    const double y = te.y.three_sigma.three_sigma.inArcseconds();
    const double z = te.z.three_sigma.three_sigma.inArcseconds();
    // Single-star centroid noise of ~0.017 px (0.6") over 13 stars: a few tenths of an arcsecond.
    EXPECT_GT(x, 0.05);
    EXPECT_LT(x, 1.0);
    EXPECT_NEAR(y / x, 1.0, 0.25);
    // The 13-star pattern's geometry predicts a roll 6.9 times the cross-axis error.
    EXPECT_GT(z / x, 5.0);
    EXPECT_LT(z / x, 9.0);
}

} // namespace
} // namespace starbench::hal::sim
