#pragma once

// The star simulator conformance suite: what every StarSimulator backend must do, written
// once (see turntable_conformance.h). It needs only the star simulator on the bench.
#include "hal/api/device_fault.h"
#include "hal/conformance/bench_factory.h"

#include <cmath>
#include <cstddef>
#include <gtest/gtest.h>
#include <limits>
#include <optional>
#include <set>

namespace starbench::hal::conformance {

// A device may hold the magnitude at a resolution of 0.01 mag (a register in hundredths).
constexpr double kMagnitudeResolution = 0.005;

class StarSimulatorConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.star_simulator);
    }
    StarSimulator &simulator() { return *bench_.star_simulator; }
    Bench bench_;
};

TEST_P(StarSimulatorConformance, switchesTheStarOffAndOn)
{
    simulator().setStarOn(false);
    EXPECT_FALSE(simulator().isStarOn());
    simulator().setStarOn(true);
    EXPECT_TRUE(simulator().isStarOn());
    simulator().setStarOn(true);  // switching on what is on changes nothing
    EXPECT_TRUE(simulator().isStarOn());
    simulator().setStarOn(false);
    EXPECT_FALSE(simulator().isStarOn());
}

TEST_P(StarSimulatorConformance, setsTheMagnitudeAcrossItsRange)
{
    for (const double magnitude : {5.5, -1.0, 0.0, 3.25, 9.75, 11.5}) {
        simulator().setMagnitude(magnitude);
        EXPECT_NEAR(simulator().magnitude(), magnitude, kMagnitudeResolution) << "set to " << magnitude;
    }
}

TEST_P(StarSimulatorConformance, refusesAnImpossibleMagnitudeAndKeepsTheLastOne)
{
    simulator().setMagnitude(5.5);
    EXPECT_THROW(simulator().setMagnitude(40.0), DeviceFault);
    EXPECT_THROW(simulator().setMagnitude(-40.0), DeviceFault);
    EXPECT_THROW(simulator().setMagnitude(std::nan("")), DeviceFault);
    EXPECT_THROW(simulator().setMagnitude(std::numeric_limits<double>::infinity()), DeviceFault);
    EXPECT_NEAR(simulator().magnitude(), 5.5, kMagnitudeResolution);
}

TEST_P(StarSimulatorConformance, switchesBetweenTheSingleStarAndTheStaticPattern)
{
    simulator().setMode(StarSimulatorMode::StaticPattern);
    EXPECT_EQ(simulator().mode(), StarSimulatorMode::StaticPattern);
    simulator().setMode(StarSimulatorMode::SingleStar);
    EXPECT_EQ(simulator().mode(), StarSimulatorMode::SingleStar);
    simulator().setMode(StarSimulatorMode::StaticPattern);
    EXPECT_EQ(simulator().mode(), StarSimulatorMode::StaticPattern);
}

// A stated magnitude range is the one setMagnitude honours: both ends are accepted, a
// magnitude just beyond either is refused. A device that cannot say states none.
TEST_P(StarSimulatorConformance, honoursTheMagnitudeRangeItStates)
{
    const std::optional<MagnitudeRange> range = simulator().magnitudeRange();
    if (!range)
        GTEST_SKIP() << "the device states no magnitude range";
    ASSERT_TRUE(std::isfinite(range->brightest) && std::isfinite(range->faintest));
    ASSERT_LT(range->brightest, range->faintest);
    simulator().setMagnitude(range->brightest);
    EXPECT_NEAR(simulator().magnitude(), range->brightest, kMagnitudeResolution);
    simulator().setMagnitude(range->faintest);
    EXPECT_NEAR(simulator().magnitude(), range->faintest, kMagnitudeResolution);
    EXPECT_THROW(simulator().setMagnitude(range->faintest + 0.1), DeviceFault);
    EXPECT_THROW(simulator().setMagnitude(range->brightest - 0.1), DeviceFault);
    EXPECT_NEAR(simulator().magnitude(), range->faintest, kMagnitudeResolution);
}

// The method's static pattern: 13 distinct stars, unit directions in front of the sensor.
TEST_P(StarSimulatorConformance, theStaticPatternIsTheMethodsThirteenStars)
{
    simulator().setMode(StarSimulatorMode::StaticPattern);
    const std::vector<CatalogueStar> stars = simulator().catalogue();
    ASSERT_EQ(stars.size(), 13u);
    std::set<int> ids;
    for (const CatalogueStar &s : stars) {
        ids.insert(s.id);
        EXPECT_NEAR(s.x * s.x + s.y * s.y + s.z * s.z, 1.0, 1e-8) << "star " << s.id;  // 1e-9 per register count
        EXPECT_GT(s.z, 0.0) << "star " << s.id << " points away from the sensor";
        EXPECT_TRUE(std::isfinite(s.magnitude)) << "star " << s.id;
    }
    EXPECT_EQ(ids.size(), stars.size()) << "star ids repeat";
    for (std::size_t i = 0; i < stars.size(); ++i)
        for (std::size_t j = i + 1; j < stars.size(); ++j) {
            const double cos_angle = stars[i].x * stars[j].x + stars[i].y * stars[j].y + stars[i].z * stars[j].z;
            EXPECT_LT(cos_angle, 1.0 - 1e-9) << "stars " << stars[i].id << " and " << stars[j].id << " coincide";
        }
}

TEST_P(StarSimulatorConformance, theCatalogueDoesNotDependOnTheModeOrTheMagnitude)
{
    simulator().setMode(StarSimulatorMode::StaticPattern);
    const std::vector<CatalogueStar> before = simulator().catalogue();
    simulator().setMode(StarSimulatorMode::SingleStar);
    simulator().setMagnitude(2.0);
    const std::vector<CatalogueStar> after = simulator().catalogue();
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        EXPECT_EQ(after[i].id, before[i].id);
        EXPECT_DOUBLE_EQ(after[i].x, before[i].x);
        EXPECT_DOUBLE_EQ(after[i].y, before[i].y);
        EXPECT_DOUBLE_EQ(after[i].z, before[i].z);
    }
}

} // namespace starbench::hal::conformance
