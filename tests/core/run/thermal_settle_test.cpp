// The thermal settle criterion on the virtual clock: a chamber step settles once the
// sensor's rate stays below the threshold for the hold, a drifting sensor times out, and a
// bad criterion is refused by field.
#include "core/run/thermal_settle.h"
#include "hal/sim/sim_bench.h"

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
