// Every named fault mode of the simulated devices produces the error or state the real
// device would report, switched on in the configuration or at run time.
#include "core/spots/window_centroid.h"
#include "hal/api/device_fault.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_world.h"

#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

std::string faultOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const DeviceFault &e) {
        return e.what();
    }
    return "(no fault)";
}

struct FaultBench {
    explicit FaultBench(const FaultConfig &faults = {})
    {
        SimConfig c;
        c.faults = faults;
        bench = makeSimulatedBench(c, world);
    }
    Bench bench;
    std::shared_ptr<SimWorld> world;
};

class MoveFault : public testing::TestWithParam<std::pair<bool FaultConfig::*, const char *>> {};

TEST_P(MoveFault, stopsPartWayAndLatches)
{
    FaultConfig f;
    f.*(GetParam().first) = true;
    f.move_fault_fraction = 0.4;
    FaultBench fb(f);
    fb.bench.turntable->moveTo({5.0, 0.0});
    fb.bench.turntable->waitUntilStopped(std::chrono::seconds(10));
    const TurntableStatus s = fb.bench.turntable->status();
    EXPECT_TRUE(s.faulted);
    EXPECT_NE(s.fault_text.find(GetParam().second), std::string::npos) << s.fault_text;
    EXPECT_NEAR(s.position.rotation_deg, 2.0, 1e-3);
    EXPECT_FALSE(s.in_position);
    EXPECT_NE(faultOf([&] { fb.bench.turntable->moveTo({0.0, 0.0}); }).find("faulted"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Turntable, MoveFault,
                         testing::Values(std::make_pair(&FaultConfig::turntable_stall, "stall"),
                                         std::make_pair(&FaultConfig::turntable_following_error, "following error"),
                                         std::make_pair(&FaultConfig::turntable_limit_hit, "hard limit")));

TEST(SimFaults, turntableThatDoesNotRespondTimesOutOnEveryCall)
{
    FaultConfig f;
    f.turntable_no_response = true;
    FaultBench fb(f);
    EXPECT_NE(faultOf([&] { fb.bench.turntable->moveTo({1.0, 0.0}); }).find("no response"), std::string::npos);
    EXPECT_NE(faultOf([&] { fb.bench.turntable->status(); }).find("no response"), std::string::npos);
}

TEST(SimFaults, linkIsLostAfterTheConfiguredNumberOfCommands)
{
    FaultConfig f;
    f.turntable_comm_loss_after = 3;
    FaultBench fb(f);
    fb.bench.turntable->moveTo({0.1, 0.0});
    fb.bench.turntable->jog(TurntableAxis::Tilt, 0.1);
    fb.bench.turntable->stop();
    EXPECT_NE(faultOf([&] { fb.bench.turntable->moveTo({0.0, 0.0}); }).find("communication lost"), std::string::npos);
    EXPECT_NE(faultOf([&] { fb.bench.turntable->status(); }).find("communication lost"), std::string::npos);
}

TEST(SimFaults, everyNthCaptureIsDropped)
{
    FaultConfig f;
    f.sensor_drop_every = 3;
    FaultBench fb(f);
    const PixelWindow w{1000, 1000, 16, 16};
    fb.bench.star_sensor->captureWindow(w);
    fb.bench.star_sensor->captureWindow(w);
    EXPECT_NE(faultOf([&] { fb.bench.star_sensor->captureWindow(w); }).find("dropped"), std::string::npos);
    EXPECT_NO_THROW(fb.bench.star_sensor->captureWindow(w));
}

TEST(SimFaults, stuckSensorRepeatsItsLastFrame)
{
    FaultBench fb;
    const PixelWindow w{1010, 1010, 16, 16};
    const Frame before = fb.bench.star_sensor->captureWindow(w);
    FaultConfig f;
    f.sensor_stuck = true;
    fb.world->setFaults(f);  // switched at run time
    const Frame a = fb.bench.star_sensor->captureWindow(w);
    const Frame b = fb.bench.star_sensor->captureWindow(w);
    EXPECT_EQ(a.pixels, before.pixels);
    EXPECT_EQ(b.pixels, before.pixels);
    EXPECT_EQ(b.sequence, before.sequence);
    EXPECT_GT(b.timestamp_s, before.timestamp_s);
    fb.world->setFaults({});
    EXPECT_NE(fb.bench.star_sensor->captureWindow(w).pixels, before.pixels);
}

TEST(SimFaults, saturatingSensorFlagsTheSpot)
{
    FaultConfig f;
    f.sensor_saturate = true;
    FaultBench fb(f);
    const Frame frame = fb.bench.star_sensor->captureWindow({1012, 1012, 24, 24});
    CogOptions cog;
    cog.saturation_adu = fb.bench.star_sensor->info().saturation_adu;
    EXPECT_EQ(cog.saturation_adu, 60100);  // full well 60 000 e- at 1 e-/ADU over a 100 ADU bias
    const auto spot = centroidThresholdedCog({frame.pixels.data(), 24, 24, 24, 1012, 1012}, cog);
    ASSERT_TRUE(spot);
    EXPECT_TRUE(spot->saturated);
}

TEST(SimFaults, lampFailureDarkensTheStarAndRefusesToLight)
{
    FaultBench fb;
    FaultConfig f;
    f.lamp_failure = true;
    fb.world->setFaults(f);
    EXPECT_FALSE(fb.bench.star_simulator->isStarOn());
    EXPECT_NE(faultOf([&] { fb.bench.star_simulator->setStarOn(true); }).find("lamp failure"), std::string::npos);
    const Frame frame = fb.bench.star_sensor->captureWindow({1012, 1012, 24, 24});
    EXPECT_FALSE(centroidThresholdedCog({frame.pixels.data(), 24, 24, 24, 1012, 1012}).has_value());
}

TEST(SimFaults, environmentOutOfRangeReadsOutsideTheLabConditions)
{
    FaultConfig f;
    f.environment_out_of_range = true;
    FaultBench fb(f);
    const EnvironmentReading r = fb.bench.environment->read();
    EXPECT_GT(r.temperature_c, 23.0);  // lab limits: 20 +- 3 degC, 40..80 %RH
    EXPECT_GT(r.relative_humidity_pct, 80.0);
}

TEST(SimFaults, settledComesAfterTheRingingDiesDown)
{
    FaultBench fb;
    fb.bench.turntable->moveTo({0.5, 0.0});
    fb.bench.turntable->waitUntilStopped(std::chrono::seconds(5));
    TurntableStatus s = fb.bench.turntable->status();
    EXPECT_TRUE(s.in_position);
    EXPECT_FALSE(s.settled);  // 2" of ringing decaying with 50 ms
    fb.bench.star_sensor->captureWindow({0, 0, 8, 8});  // 100 ms exposure lets time pass
    fb.bench.star_sensor->captureWindow({0, 0, 8, 8});
    EXPECT_TRUE(fb.bench.turntable->status().settled);
}

} // namespace
} // namespace starbench::hal::sim
