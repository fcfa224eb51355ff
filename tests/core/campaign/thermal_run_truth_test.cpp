// Truth recovery of the thermal procedure through the whole run on the simulated bench, on
// the virtual clock: the plan's profile 20, 30, 40, 30, 20 C, the runner setting the
// chamber and waiting on the settle criterion, the session recording each plateau's
// captures with the sensor's temperature, then the campaign's analysis and its limits.
// The injected focal-plane coefficient comes back within 5 %; the hysteresis interval
// holds 0 without one and excludes it, near the injected value, with one.
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"
#include "core/campaign/run_preparation.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kShiftXPxPerC = 0.05;
constexpr double kShiftYPxPerC = -0.03;

hal::sim::SimConfig thermalBench(double hysteresis_x_px, double hysteresis_y_px)
{
    hal::sim::SimConfig c;
    c.clock = hal::sim::ClockMode::Virtual;
    c.optics.thermal_shift_x_px_per_c = kShiftXPxPerC;
    c.optics.thermal_shift_y_px_per_c = kShiftYPxPerC;
    c.optics.thermal_hysteresis_x_px = hysteresis_x_px;
    c.optics.thermal_hysteresis_y_px = hysteresis_y_px;
    c.environment.chamber_time_constant_s = 300.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

bool holds(const ConfidenceInterval &interval, double value)
{
    return interval.lower <= value && value <= interval.upper;
}

class ThermalRunTruth : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-thermal-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    struct Outcome {
        CampaignResult result;
        double virtual_s = 0.0;
        double wall_s = 0.0;
        DryRunReport dry_run;
    };

    Outcome run(const hal::sim::SimConfig &config)
    {
        hal::Bench bench = hal::sim::makeSimulatedBench(config);
        PlanParameters p;
        p.procedure = Procedure::Thermal;
        // The lab's drift moves the sensor by up to 0.015 C/min: the threshold sits above it.
        p.thermal.settle_rate_c_per_min = 0.02;
        p.thermal.settle_timeout_s = 20000.0;
        const Plan plan = buildPlan(p, planInstrumentOf(bench));
        Outcome out;
        out.dry_run = dryRun(plan);
        RunOptions options;
        SessionHeader header;
        header.procedure = "thermal";
        header.plan_json = planToJson(plan);
        header.bench_json = "{}";
        header.run_options_json = runOptionsToJson(options);
        std::unique_ptr<Session> session =
            makeSqliteSessionStorage()->create((dir_ / ("s" + std::to_string(runs_++) + ".starbench")).string(), header);
        Runner runner(plan, prepareRunDevices(bench, plan), *session, options);
        const auto wall_start = std::chrono::steady_clock::now();
        const double start_s = bench.clock->nowS();
        const RunSummary summary = runner.run();
        out.virtual_s = bench.clock->nowS() - start_s;
        out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
        EXPECT_EQ(summary.steps_skipped, 0);
        session->close();
        out.result = analyseSession(*session, AnalysisOptions{});
        return out;
    }

    fs::path dir_;
    int runs_ = 0;
};

constexpr double kPixelArcsec = 20.0 * 3600.0 / 2048.0;

TEST_F(ThermalRunTruth, theCoefficientComesBackWithin5PercentWithoutHysteresisAndTheLimitsJudgeIt)
{
    const Outcome out = run(thermalBench(0.0, 0.0));
    EXPECT_TRUE(out.dry_run.ok);
    // The simulated chamber states its range and time constant: each plateau estimated, not
    // counted at its timeout; the estimate within a factor of two of the run.
    EXPECT_LT(out.dry_run.estimated_duration_s, 5 * 20000.0);
    EXPECT_GT(out.virtual_s, 0.5 * out.dry_run.estimated_duration_s);
    EXPECT_LT(out.virtual_s, 2.0 * out.dry_run.estimated_duration_s);
    EXPECT_GT(out.virtual_s, 5 * 2000.0);  // hours of bench time ...
    EXPECT_LT(out.wall_s, 60.0);           // ... in seconds
    RecordProperty("virtual_s", std::to_string(out.virtual_s));
    RecordProperty("wall_s", std::to_string(out.wall_s));

    const CampaignResult &result = out.result;
    ASSERT_TRUE(result.thermal) << (result.not_analysed.empty() ? "" : result.not_analysed.front().reason);
    const ThermalResult &t = *result.thermal;
    ASSERT_EQ(t.plateaus.size(), 5u);
    EXPECT_EQ(t.positions, 3);
    EXPECT_EQ(t.hysteresis_pairs, 6);
    // The plateaus reach their setpoints plus the sensor's 2 C above the chamber's air.
    EXPECT_NEAR(t.plateaus[2].sensor_temperature_c, 42.0, 0.5);
    EXPECT_TRUE(t.plateaus[3].down_leg);
    EXPECT_FALSE(t.plateaus[1].down_leg);
    const double x_truth = kShiftXPxPerC * kPixelArcsec;
    const double y_truth = kShiftYPxPerC * kPixelArcsec;
    EXPECT_NEAR(t.x.coefficient_arcsec_per_c, x_truth, 0.05 * std::fabs(x_truth));
    EXPECT_NEAR(t.y.coefficient_arcsec_per_c, y_truth, 0.05 * std::fabs(y_truth));
    EXPECT_TRUE(holds(t.x.hysteresis_interval, 0.0))
        << t.x.hysteresis_interval.lower << " .. " << t.x.hysteresis_interval.upper;
    EXPECT_TRUE(holds(t.y.hysteresis_interval, 0.0))
        << t.y.hysteresis_interval.lower << " .. " << t.y.hysteresis_interval.upper;
    RecordProperty("coefficient_x_arcsec_per_c", std::to_string(t.x.coefficient_arcsec_per_c));
    RecordProperty("coefficient_y_arcsec_per_c", std::to_string(t.y.coefficient_arcsec_per_c));

    // The figures and their limits: the coefficient's size against arcsec/degC.
    const std::vector<ResultFigure> figures = resultFigures(result);
    const auto figure = [&](const std::string &quantity) -> const ResultFigure * {
        for (const ResultFigure &f : figures)
            if (f.quantity == quantity)
                return &f;
        return nullptr;
    };
    const ResultFigure *coefficient_x = figure("thermal.bias_coefficient.x");
    ASSERT_NE(coefficient_x, nullptr);
    EXPECT_EQ(std::string(coefficient_x->unit), "arcsec/degC");
    EXPECT_TRUE(coefficient_x->has_interval);
    ASSERT_NE(figure("thermal.hysteresis.y"), nullptr);
    const std::vector<SpecificationCheck> checks = checkSpecification(
        result, {{"thermal.bias_coefficient.x", 1.5 * std::fabs(x_truth)}, {"thermal.bias_coefficient.y", 0.5 * std::fabs(y_truth)}});
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_TRUE(checks[0].quantity == "thermal.bias_coefficient.x" ? checks[0].pass : checks[1].pass);
    EXPECT_FALSE(checks[0].quantity == "thermal.bias_coefficient.y" ? checks[0].pass : checks[1].pass);
    EXPECT_FALSE(limitRefusal("thermal.hysteresis.x"));
    EXPECT_TRUE(limitRefusal("thermal.bias_coefficient.z"));

    // The result's JSON carries the details and reads back with the coefficient's unit.
    const std::string json = campaignResultToJson(result, "test", "2026-01-01T00:00:00Z");
    EXPECT_NE(json.find("\"thermal\""), std::string::npos);
    EXPECT_NE(json.find("\"coefficient_arcsec_per_c\""), std::string::npos);
    EXPECT_NE(json.find("\"arcsec/degC\""), std::string::npos);
    const StoredResult stored = storedResultFromJson(json);
    bool read_back = false;
    for (const ResultFigure &f : stored.figures)
        if (f.quantity == "thermal.bias_coefficient.x") {
            read_back = true;
            EXPECT_EQ(std::string(f.unit), "arcsec/degC");
            EXPECT_EQ(f.value_arcsec, coefficient_x->value_arcsec);
        }
    EXPECT_TRUE(read_back);
}

// Three plateaus at one position leave the fits without residual degrees of freedom and
// the hysteresis one pair: figures without intervals, which the stored result reads back.
TEST_F(ThermalRunTruth, aProfileTooShortForIntervalsStoresFiguresWithoutThem)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(thermalBench(0.0, 0.0));
    PlanParameters p;
    p.procedure = Procedure::Thermal;
    p.thermal.setpoints_c = {20.0, 30.0, 20.0};
    p.thermal.settle_rate_c_per_min = 0.02;
    p.thermal.settle_timeout_s = 20000.0;
    p.thermal.positions = 1;
    p.thermal.captures = 5;
    const Plan plan = buildPlan(p, planInstrumentOf(bench));
    RunOptions options;
    SessionHeader header;
    header.procedure = "thermal";
    header.plan_json = planToJson(plan);
    header.bench_json = "{}";
    header.run_options_json = runOptionsToJson(options);
    std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / "short.starbench").string(), header);
    Runner runner(plan, prepareRunDevices(bench, plan), *session, options);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    session->close();
    const CampaignResult result = analyseSession(*session, AnalysisOptions{});
    ASSERT_TRUE(result.thermal);
    int figures = 0;
    for (const ResultFigure &f : resultFigures(result))
        if (f.quantity.rfind("thermal.", 0) == 0) {
            ++figures;
            EXPECT_FALSE(f.has_interval) << f.quantity;
        }
    EXPECT_EQ(figures, 4);
    const StoredResult stored = storedResultFromJson(campaignResultToJson(result, "test", "2026-01-01T00:00:00Z"));
    EXPECT_EQ(stored.figures.size(), resultFigures(result).size());
}

TEST_F(ThermalRunTruth, anInjectedHysteresisComesBackThroughTheRun)
{
    const double hx_px = 0.15, hy_px = -0.08;
    const Outcome out = run(thermalBench(hx_px, hy_px));
    ASSERT_TRUE(out.result.thermal);
    const ThermalResult &t = *out.result.thermal;
    EXPECT_NEAR(t.x.hysteresis_arcsec, hx_px * kPixelArcsec, 0.1 * hx_px * kPixelArcsec);
    EXPECT_NEAR(t.y.hysteresis_arcsec, hy_px * kPixelArcsec, 0.1 * std::fabs(hy_px) * kPixelArcsec);
    EXPECT_FALSE(holds(t.x.hysteresis_interval, 0.0));
    EXPECT_FALSE(holds(t.y.hysteresis_interval, 0.0));
    EXPECT_NEAR(t.x.coefficient_arcsec_per_c, kShiftXPxPerC * kPixelArcsec, 0.05 * kShiftXPxPerC * kPixelArcsec);
    RecordProperty("hysteresis_x_arcsec", std::to_string(t.x.hysteresis_arcsec));
}

} // namespace
} // namespace starbench
