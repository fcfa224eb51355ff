// The thermal settle criterion on the virtual clock: a chamber step settles once the
// sensor's rate stays below the threshold for the hold (counted once the chamber's air is
// at its setpoint), a drifting sensor times out, the wait passes in short slices, and a
// bad criterion is refused by field.
#include "core/run/thermal_settle.h"
#include "hal/sim/sim_bench.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace starbench {
namespace {

hal::sim::SimConfig chamber()
{
    hal::sim::SimConfig c;
    c.clock = hal::sim::ClockMode::Virtual;
    c.environment.temperature_drift_c = 0.0;
    c.environment.sensor_above_lab_c = 0.0;
    c.environment.chamber_time_constant_s = 300.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

TEST(ThermalSettle, aChamberStepSettlesWhenTheRateStaysLowForTheHold)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(chamber());
    bench.environment->setSetpointC(30.0);
    const ThermalSettleCriterion criterion{0.01, 300.0, 10.0, 20000.0};
    const auto sensor_c = [&] { return bench.star_sensor->temperatureC(); };
    const ThermalSettleOutcome outcome = waitForThermalSettle(sensor_c, *bench.clock, criterion);
    ASSERT_TRUE(outcome.settled) << outcome.text();
    EXPECT_LT(outcome.last_rate_c_per_min, 0.01);
    // The cascade is 30 - 20 e^(-t / 600) + 10 e^(-t / 300): its rate, nearly
    // 2 C/min e^(-t / 600), falls below 0.01 C/min at t = 600 ln(200) = 3179 s, and the
    // hold adds 300 s (to the next 10 s sample).
    EXPECT_GT(outcome.waited_s, 3450.0);
    EXPECT_LT(outcome.waited_s, 3500.0);
    EXPECT_NEAR(outcome.temperature_c, 30.0, 0.1);
    EXPECT_NE(outcome.text().find("settled at"), std::string::npos);
}

// Right after a setpoint step the sensor, behind the air, has not yet begun to follow: its
// rate starts at 0 and stays below 0.05 C/min for the first half minute. A short hold
// passes there unless the calm run waits for the air to reach the setpoint.
TEST(ThermalSettle, theSensorsSlowStartPassesForSettledUnlessTheAirMustFirstReachTheSetpoint)
{
    const ThermalSettleCriterion criterion{0.05, 20.0, 10.0, 20000.0};
    {
        hal::Bench bench = hal::sim::makeSimulatedBench(chamber());
        bench.environment->setSetpointC(25.0);
        const ThermalSettleOutcome fooled =
            waitForThermalSettle([&] { return bench.star_sensor->temperatureC(); }, *bench.clock, criterion);
        EXPECT_TRUE(fooled.settled);
        EXPECT_LT(fooled.waited_s, 60.0);
        EXPECT_LT(fooled.temperature_c, 20.1) << "still at the start";
    }
    hal::Bench bench = hal::sim::makeSimulatedBench(chamber());
    bench.environment->setSetpointC(25.0);
    const ThermalSettleOutcome outcome = waitForThermalSettle(
        [&] { return bench.star_sensor->temperatureC(); }, *bench.clock, criterion, {},
        [&] { return std::fabs(bench.environment->read().temperature_c - 25.0) <= kChamberAtSetpointC; });
    ASSERT_TRUE(outcome.settled) << outcome.text();
    // The air within 0.5 C at 300 ln(10) = 691 s; the sensor's rate, near
    // 0.5 C/min e^(-t / 600), below 0.05 C/min from 600 ln(10) = 1382 s.
    EXPECT_GT(outcome.waited_s, 1300.0);
    // Settled at 0.05 C/min with tau 600 s: within 0.05 / 60 x 600 = 0.5 C of the air.
    EXPECT_NEAR(outcome.temperature_c, 25.0 - 0.5, 0.05);

    // Air that never reaches the setpoint: not settled, and the outcome says why.
    const ThermalSettleOutcome never = waitForThermalSettle(
        [&] { return bench.star_sensor->temperatureC(); }, *bench.clock, {0.05, 20.0, 10.0, 600.0}, {},
        [] { return false; });
    EXPECT_FALSE(never.settled);
    EXPECT_NE(never.text().find("the chamber's air has not reached its setpoint"), std::string::npos) << never.text();
}

TEST(ThermalSettle, aSensorStillChangingAtTheTimeoutIsNotSettled)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(chamber());
    bench.environment->setSetpointC(60.0);
    const ThermalSettleCriterion criterion{0.01, 300.0, 10.0, 600.0};
    const ThermalSettleOutcome outcome =
        waitForThermalSettle([&] { return bench.star_sensor->temperatureC(); }, *bench.clock, criterion);
    EXPECT_FALSE(outcome.settled);
    EXPECT_GE(outcome.waited_s, 600.0);
    EXPECT_LT(outcome.waited_s, 620.0);
    EXPECT_GT(outcome.last_rate_c_per_min, 0.01);
    EXPECT_NE(outcome.text().find("not settled after 600 s"), std::string::npos) << outcome.text();
}

// The clock of a bench, whose longest single sleep is kept.
class SleepRecordingClock : public hal::Clock {
public:
    explicit SleepRecordingClock(hal::Clock &clock) : clock_(clock) {}
    double nowS() const override { return clock_.nowS(); }
    void sleepFor(double duration_s) override
    {
        longest_sleep_s = std::max(longest_sleep_s, duration_s);
        clock_.sleepFor(duration_s);
    }
    double longest_sleep_s = 0.0;

private:
    hal::Clock &clock_;
};

// Between samples 10 s apart the wait sleeps in slices of 0.25 s, calling back after each:
// the samples' times, and so the outcome, are those of whole intervals, and a callback
// that throws ends the wait within a slice of when it chose to.
TEST(ThermalSettle, theWaitPassesInShortSlicesAndACallbackThatThrowsEndsItThere)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(chamber());
    bench.environment->setSetpointC(30.0);
    SleepRecordingClock clock(*bench.clock);
    const ThermalSettleCriterion criterion{0.01, 300.0, 10.0, 20000.0};
    const auto sensor_c = [&] { return bench.star_sensor->temperatureC(); };
    long slices = 0;
    const ThermalSettleOutcome outcome = waitForThermalSettle(sensor_c, clock, criterion, [&] { ++slices; });
    ASSERT_TRUE(outcome.settled) << outcome.text();
    EXPECT_LE(clock.longest_sleep_s, kThermalSettleSliceS);
    const double samples = outcome.waited_s / criterion.sample_interval_s;
    EXPECT_NEAR(samples, std::round(samples), 1e-6) << "every sample a whole interval after the start";
    EXPECT_GE(slices, static_cast<long>(outcome.waited_s / kThermalSettleSliceS) - 1);

    struct Abort {};
    bench.environment->setSetpointC(40.0);
    const double start_s = clock.nowS();
    const double abort_after_s = 1234.1;
    try {
        waitForThermalSettle(sensor_c, clock, criterion, [&] {
            if (clock.nowS() - start_s >= abort_after_s)
                throw Abort{};
        });
        ADD_FAILURE() << "the wait ended without the abort";
    } catch (const Abort &) {
        EXPECT_GE(clock.nowS() - start_s, abort_after_s);
        EXPECT_LE(clock.nowS() - start_s, abort_after_s + kThermalSettleSliceS + 1e-9);
    }
}

std::string refusal(const ThermalSettleCriterion &c)
{
    try {
        validateSettleCriterion(c);
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "accepted";
}

TEST(ThermalSettle, aBadCriterionIsRefusedByField)
{
    EXPECT_EQ(refusal({}), "accepted");
    EXPECT_NE(refusal({0.0, 300.0, 10.0, 7200.0}).find("max_rate_c_per_min"), std::string::npos);
    EXPECT_NE(refusal({0.05, 300.0, 400.0, 7200.0}).find("sample_interval_s: expected at most hold_s"),
              std::string::npos);
    EXPECT_NE(refusal({0.05, 300.0, 10.0, 100.0}).find("timeout_s: expected at least hold_s"), std::string::npos);
    EXPECT_NE(refusal({0.05, std::nan(""), 10.0, 7200.0}).find("hold_s"), std::string::npos);
}

} // namespace
} // namespace starbench
