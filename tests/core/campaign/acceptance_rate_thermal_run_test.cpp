// An acceptance run that includes the rate sweeps and the thermal profile
// (acceptance.include = rate, thermal) records and analyses them as each procedure alone
// does, beside the method's four, on the simulated bench (virtual clock).
//
// The bench: the ideal sensor with shot noise, 5 e- read noise and 200 e-/s of background,
// a magnitude-4 star, a Gaussian PSF of sigma 0.8 px, time tags 8 ms late, a focal plane that moves 0.05 px/C
// in X and -0.03 px/C in Y with the sensor's temperature, and the chamber's air and the
// sensor following a setpoint with time constants of 300 s and 600 s. The lab does not
// drift, so the chamber starts each thermal part from the same 20 C.
//
// The figures are not bit-equal: the simulator draws every frame's noise from one stream
// along the session, so the method's four parts before the included ones leave it at
// another point and the sweeps and plateaus see other noise. What is the same is the plan
// of each part, the samples and their valid count (the bright star is tracked at every
// rate), the plateaus' setpoints and legs; the statistics agree within their own
// uncertainty (4 sigmas: a false failure once in some 16 000 comparisons):
// - the lag: within 4 sigma of the difference of two independent estimates,
//   4 sqrt(s_a^2 + s_b^2), each s from its 95 % interval's half-width over its t quantile
//   (taken as 2: hundreds of degrees of freedom); and both within the 5 % or
//   0.1 ms of the injected 8 ms;
// - each rate's mean error along the motion: within 4 sigma of the difference of two
//   means of N samples, 4 sqrt(2) sigma / sqrt(N), sigma the larger of the two runs' noise
//   / 3 along the motion;
// - the noise: each 3-sigma ratio within 4 of its sigmas, a sigma from n degrees of
//   freedom (the samples less two per sweep's line) being known to 1 / sqrt(2 n), the
//   ratio of two to sqrt(1 / 2 n_a + 1 / 2 n_b) (8.3 % at 146 each: 33 %), and the mean of
//   the 8 ratios (two axes of four sweeps) within 4 sigmas of a mean of 8 (12 %);
// - the thermal coefficient: within 4 sqrt(s_a^2 + s_b^2), s from each 95 % interval's
//   half-width over t(0.975, 6) = 2.447 (10 plateau-positions, 4 parameters); and both
//   within the 5 % of the injected one;
// - each plateau's sensor temperature within 0.3 C (the settle criterion stops each wait
//   with the sensor within 0.02 C/min x 600 s = 0.2 C of the chamber; the two runs stop
//   on different samples of the same curve);
// - the hysteresis interval holds 0 in both, none being injected.
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/run_preparation.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kLatencyMs = 8.0;
constexpr double kShiftXPxPerC = 0.05;
constexpr double kShiftYPxPerC = -0.03;
constexpr double kPixelArcsec = 20.0 * 3600.0 / 2048.0;
constexpr int kRateSamples = 150;

hal::sim::SimConfig rateAndThermalBench()
{
    hal::sim::SimConfig c = hal::sim::idealConfig();
    c.detector.shot_noise = true;
    c.detector.read_noise_e = 5.0;
    c.detector.background_e_per_s = 200.0;
    c.spot.psf_sigma_x_px = 0.8;
    c.spot.psf_sigma_y_px = 0.8;
    c.exposure_ms = 100.0;
    c.star_magnitude = 4.0;
    c.timing.time_tag_latency_ms = kLatencyMs;
    c.optics.thermal_shift_x_px_per_c = kShiftXPxPerC;
    c.optics.thermal_shift_y_px_per_c = kShiftYPxPerC;
    c.environment.chamber_time_constant_s = 300.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

// The included parts' own parameters, small enough to run in seconds.
PlanParameters includedParameters(Procedure procedure)
{
    PlanParameters p;
    p.procedure = procedure;
    p.seed = 19;
    p.rate.rates_deg_s = {0.5, 2.0};
    p.rate.axes = {RateAxis::Azimuth, RateAxis::Tilt};
    p.rate.samples = kRateSamples;
    p.thermal.settle_rate_c_per_min = 0.02;
    p.thermal.settle_hold_s = 120.0;
    p.thermal.settle_timeout_s = 20000.0;
    p.thermal.positions = 2;
    p.thermal.captures = 10;
    return p;
}

PlanParameters acceptanceIncluding(std::vector<Procedure> include)
{
    PlanParameters p = includedParameters(Procedure::Acceptance);
    p.acceptance_include = std::move(include);
    p.te_static = {20.0, 5.0, 10.0};
    p.te_single.positions = 4;
    p.te_single.captures = 10;
    p.hsfe.steps_per_route = 6;
    p.hsfe.captures_per_step = 3;
    p.lsfe.positions = 30;
    p.lsfe.captures = 3;
    return p;
}

bool holds(const ConfidenceInterval &interval, double value)
{
    return interval.lower <= value && value <= interval.upper;
}

double halfWidth(const ConfidenceInterval &interval)
{
    return 0.5 * (interval.upper - interval.lower);
}

const SpecificationCheck *checkOf(const std::vector<SpecificationCheck> &checks, const std::string &quantity)
{
    const auto found = std::find_if(checks.begin(), checks.end(),
                                    [&](const SpecificationCheck &c) { return c.quantity == quantity; });
    return found == checks.end() ? nullptr : &*found;
}

class AcceptanceRateThermalRun : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-acceptance-rate-thermal-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    struct Outcome {
        Plan plan;
        CampaignResult result;
        double wall_s = 0.0;
    };

    Outcome runAndAnalyse(const PlanParameters &parameters)
    {
        hal::Bench bench = hal::sim::makeSimulatedBench(rateAndThermalBench());
        Outcome out;
        out.plan = buildPlan(parameters, planInstrumentOf(bench));
        const DryRunReport dry = dryRun(out.plan);
        EXPECT_TRUE(dry.ok) << (dry.problems.empty() ? "" : dry.problems.front().message);
        RunOptions options;
        options.estimator = CentroidEstimator::ThresholdedCog;
        SessionHeader header;
        header.procedure = procedureName(parameters.procedure);
        header.plan_json = planToJson(out.plan);
        header.bench_json = "{}";
        header.run_options_json = runOptionsToJson(options);
        std::unique_ptr<Session> session =
            makeSqliteSessionStorage()->create((dir_ / ("s" + std::to_string(runs_++) + ".starbench")).string(), header);
        Runner runner(out.plan, prepareRunDevices(bench, out.plan), *session, options);
        const auto wall_start = std::chrono::steady_clock::now();
        const RunSummary summary = runner.run();
        out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
        EXPECT_EQ(summary.steps_skipped, 0);
        EXPECT_EQ(summary.steps_done, static_cast<int>(out.plan.steps.size()));
        session->close();
        out.result = analyseSession(*session, AnalysisOptions{});
        for (const PartFailure &f : out.result.not_analysed)
            ADD_FAILURE() << f.part << " not analysed: " << f.reason;
        return out;
    }

    fs::path dir_;
    int runs_ = 0;
};

// The plan's steps come in blocks, one per part, in partsOf's order.
std::vector<Procedure> blocksOf(const Plan &plan)
{
    std::vector<Procedure> blocks;
    for (const PlanStep &step : plan.steps)
        if (blocks.empty() || blocks.back() != step.part)
            blocks.push_back(step.part);
    return blocks;
}

void expectRateAgrees(const RateResult &alone, const RateResult &inside)
{
    EXPECT_NEAR(alone.lag_ms, kLatencyMs, std::max(0.05 * kLatencyMs, 0.1));
    EXPECT_NEAR(inside.lag_ms, kLatencyMs, std::max(0.05 * kLatencyMs, 0.1));
    const double lag_sigma_ms = std::hypot(halfWidth(alone.lag_interval_ms), halfWidth(inside.lag_interval_ms)) / 2.0;
    EXPECT_NEAR(inside.lag_ms, alone.lag_ms, 4.0 * lag_sigma_ms);
    std::printf("lag %.4f ms alone, %.4f ms in acceptance (difference's sigma %.4f ms)\n", alone.lag_ms,
                inside.lag_ms, lag_sigma_ms);
    ASSERT_EQ(alone.rates.size(), 4u);
    ASSERT_EQ(inside.rates.size(), alone.rates.size());
    double ratio_sum = 0.0, ratio_sigma_sum = 0.0;
    for (std::size_t i = 0; i < alone.rates.size(); ++i) {
        const RateAtAxis &a = alone.rates[i], &b = inside.rates[i];
        SCOPED_TRACE(a.axis + " " + std::to_string(a.rate_deg_s) + " deg/s");
        EXPECT_EQ(b.axis, a.axis);
        EXPECT_EQ(b.rate_deg_s, a.rate_deg_s);
        EXPECT_EQ(b.samples, kRateSamples);
        EXPECT_EQ(a.samples, kRateSamples);
        EXPECT_EQ(b.valid, a.valid);
        EXPECT_EQ(a.valid, kRateSamples);
        const bool along_x = a.axis == "azimuth";
        const double along_sigma = std::max(along_x ? a.noise_x_arcsec : a.noise_y_arcsec,
                                            along_x ? b.noise_x_arcsec : b.noise_y_arcsec) / 3.0;
        EXPECT_NEAR(b.mean_lag_arcsec, a.mean_lag_arcsec, 4.0 * std::sqrt(2.0) * along_sigma / std::sqrt(kRateSamples));
        ASSERT_GT(a.noise_degrees_of_freedom, 100.0);
        ASSERT_GT(b.noise_degrees_of_freedom, 100.0);
        const double ratio_sigma =
            std::sqrt(1.0 / (2.0 * a.noise_degrees_of_freedom) + 1.0 / (2.0 * b.noise_degrees_of_freedom));
        EXPECT_NEAR(b.noise_x_arcsec / a.noise_x_arcsec, 1.0, 4.0 * ratio_sigma);
        EXPECT_NEAR(b.noise_y_arcsec / a.noise_y_arcsec, 1.0, 4.0 * ratio_sigma);
        ratio_sum += b.noise_x_arcsec / a.noise_x_arcsec + b.noise_y_arcsec / a.noise_y_arcsec;
        ratio_sigma_sum += 2.0 * ratio_sigma;
        std::printf("%-8s %.1f deg/s  mean lag %.3f\" / %.3f\"  noise x %.3f\" / %.3f\"  y %.3f\" / %.3f\"\n",
                    a.axis.c_str(), a.rate_deg_s, a.mean_lag_arcsec, b.mean_lag_arcsec, a.noise_x_arcsec,
                    b.noise_x_arcsec, a.noise_y_arcsec, b.noise_y_arcsec);
    }
    EXPECT_NEAR(ratio_sum / 8.0, 1.0, 4.0 * (ratio_sigma_sum / 8.0) / std::sqrt(8.0));
    std::printf("noise ratio %.4f over 8 axis-rate pairs (its sigma %.4f)\n", ratio_sum / 8.0,
                ratio_sigma_sum / 8.0 / std::sqrt(8.0));
    EXPECT_EQ(inside.tracking_loss_deg_s.has_value(), alone.tracking_loss_deg_s.has_value());
}

void expectThermalAgrees(const ThermalResult &alone, const ThermalResult &inside)
{
    ASSERT_EQ(alone.plateaus.size(), 5u);
    ASSERT_EQ(inside.plateaus.size(), alone.plateaus.size());
    EXPECT_EQ(inside.positions, alone.positions);
    EXPECT_EQ(inside.hysteresis_pairs, alone.hysteresis_pairs);
    EXPECT_EQ(inside.degrees_of_freedom, alone.degrees_of_freedom);
    for (std::size_t i = 0; i < alone.plateaus.size(); ++i) {
        const ThermalPlateau &a = alone.plateaus[i], &b = inside.plateaus[i];
        SCOPED_TRACE("plateau " + std::to_string(i));
        EXPECT_EQ(b.setpoint_c, a.setpoint_c);
        EXPECT_EQ(b.down_leg, a.down_leg);
        EXPECT_NEAR(b.sensor_temperature_c, a.sensor_temperature_c, 0.3);
    }
    constexpr double kT975Dof6 = 2.447;
    const auto axis = [&](const ThermalAxis &a, const ThermalAxis &b, double truth_arcsec_per_c, const char *name) {
        SCOPED_TRACE(name);
        EXPECT_NEAR(a.coefficient_arcsec_per_c, truth_arcsec_per_c, 0.05 * std::fabs(truth_arcsec_per_c));
        EXPECT_NEAR(b.coefficient_arcsec_per_c, truth_arcsec_per_c, 0.05 * std::fabs(truth_arcsec_per_c));
        const double sigma = std::hypot(halfWidth(a.coefficient_interval), halfWidth(b.coefficient_interval)) / kT975Dof6;
        EXPECT_NEAR(b.coefficient_arcsec_per_c, a.coefficient_arcsec_per_c, 4.0 * sigma);
        EXPECT_TRUE(holds(a.hysteresis_interval, 0.0));
        EXPECT_TRUE(holds(b.hysteresis_interval, 0.0));
        std::printf("thermal %s: %.4f\"/C alone, %.4f\"/C in acceptance (truth %.4f, difference's sigma %.4f)\n", name,
                    a.coefficient_arcsec_per_c, b.coefficient_arcsec_per_c, truth_arcsec_per_c, sigma);
    };
    ASSERT_EQ(alone.degrees_of_freedom, 6.0);
    axis(alone.x, inside.x, kShiftXPxPerC * kPixelArcsec, "x");
    axis(alone.y, inside.y, kShiftYPxPerC * kPixelArcsec, "y");
}

TEST_F(AcceptanceRateThermalRun, theIncludedSweepsAndProfileGiveTheFiguresOfEachAlone)
{
    const Outcome rate = runAndAnalyse(includedParameters(Procedure::Rate));
    const Outcome thermal = runAndAnalyse(includedParameters(Procedure::Thermal));
    const Outcome acceptance = runAndAnalyse(acceptanceIncluding({Procedure::Rate, Procedure::Thermal}));
    std::printf("wall time: rate %.1f s, thermal %.1f s, acceptance %.1f s\n", rate.wall_s, thermal.wall_s,
                acceptance.wall_s);

    const std::vector<Procedure> parts{Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe,
                                       Procedure::Lsfe,     Procedure::Rate,     Procedure::Thermal};
    EXPECT_EQ(partsOf(acceptance.plan.parameters), parts);
    EXPECT_EQ(blocksOf(acceptance.plan), parts);
    const auto stepsOf = [](const Plan &plan, Procedure part) {
        return std::count_if(plan.steps.begin(), plan.steps.end(), [&](const PlanStep &s) { return s.part == part; });
    };
    EXPECT_EQ(stepsOf(acceptance.plan, Procedure::Rate), static_cast<long>(rate.plan.steps.size()));
    EXPECT_EQ(stepsOf(acceptance.plan, Procedure::Thermal), static_cast<long>(thermal.plan.steps.size()));

    const CampaignResult &b = acceptance.result;
    EXPECT_TRUE(b.te_static && b.te_single && b.hsfe && b.lsfe && b.budget) << "the method's four and their combination";
    ASSERT_TRUE(rate.result.rate && b.rate);
    ASSERT_TRUE(thermal.result.thermal && b.thermal);
    expectRateAgrees(*rate.result.rate, *b.rate);
    expectThermalAgrees(*thermal.result.thermal, *b.thermal);

    // The included parts' limits are judged inside acceptance as alone: the lag and the X
    // coefficient within theirs, the Y coefficient over half of its injected size.
    const SpecificationLimits limits{{"rate.latency_ms", 1.5 * kLatencyMs},
                                     {"thermal.bias_coefficient.x", 1.5 * kShiftXPxPerC * kPixelArcsec},
                                     {"thermal.bias_coefficient.y", 0.5 * std::fabs(kShiftYPxPerC) * kPixelArcsec},
                                     {"te_single.x", 100.0}};
    validateSpecificationLimits(limits, AnalysisOptions{});
    const std::vector<SpecificationCheck> inside = checkSpecification(b, limits);
    ASSERT_EQ(inside.size(), limits.size());
    std::vector<SpecificationCheck> alone = checkSpecification(rate.result, {{"rate.latency_ms", 1.5 * kLatencyMs}});
    for (const SpecificationCheck &c : checkSpecification(
             thermal.result, {{"thermal.bias_coefficient.x", 1.5 * kShiftXPxPerC * kPixelArcsec},
                              {"thermal.bias_coefficient.y", 0.5 * std::fabs(kShiftYPxPerC) * kPixelArcsec}}))
        alone.push_back(c);
    ASSERT_EQ(alone.size(), 3u);
    for (const SpecificationCheck &a : alone) {
        SCOPED_TRACE(a.quantity);
        const SpecificationCheck *c = checkOf(inside, a.quantity);
        ASSERT_NE(c, nullptr);
        EXPECT_EQ(c->pass, a.pass);
        EXPECT_EQ(c->pass, a.quantity != "thermal.bias_coefficient.y");
        EXPECT_EQ(std::string(c->unit), std::string(a.unit));
        EXPECT_EQ(c->limit_arcsec, a.limit_arcsec);
    }
    ASSERT_NE(checkOf(inside, "te_single.x"), nullptr);
    EXPECT_TRUE(checkOf(inside, "te_single.x")->pass);
    EXPECT_LT(acceptance.wall_s, 20.0);
}

// All three included, in the planner's order: each analysed beside the method's four, with
// its truth recovered and its figures named as alone.
TEST_F(AcceptanceRateThermalRun, allThreeIncludedRunInOrderAndEachIsAnalysed)
{
    PlanParameters p = acceptanceIncluding({Procedure::Sensitivity, Procedure::Rate, Procedure::Thermal});
    p.sensitivity = {8.0, 11.0, 1.0, 1, 0.6, 20};  // its limiting magnitude near 9.5 on this bench
    const Outcome out = runAndAnalyse(p);
    EXPECT_EQ(blocksOf(out.plan), (std::vector<Procedure>{Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe,
                                                          Procedure::Lsfe, Procedure::Sensitivity, Procedure::Rate,
                                                          Procedure::Thermal}));
    const CampaignResult &r = out.result;
    EXPECT_TRUE(r.te_static && r.te_single && r.hsfe && r.lsfe && r.budget);
    ASSERT_TRUE(r.sensitivity && r.rate && r.thermal);
    ASSERT_EQ(r.sensitivity->magnitudes.size(), 4u);
    EXPECT_EQ(r.sensitivity->magnitudes.front().detected, r.sensitivity->magnitudes.front().trials);
    EXPECT_EQ(r.sensitivity->magnitudes.back().detected, 0);
    ASSERT_TRUE(r.sensitivity->limiting_magnitude) << r.sensitivity->limiting_note;
    EXPECT_GT(*r.sensitivity->limiting_magnitude, 8.0);
    EXPECT_LT(*r.sensitivity->limiting_magnitude, 11.0);
    EXPECT_NEAR(r.rate->lag_ms, kLatencyMs, std::max(0.05 * kLatencyMs, 0.1));
    EXPECT_NEAR(r.thermal->x.coefficient_arcsec_per_c, kShiftXPxPerC * kPixelArcsec, 0.05 * kShiftXPxPerC * kPixelArcsec);
    const std::vector<ResultFigure> figures = resultFigures(r);
    for (const char *quantity : {"te_single.x", "hsfe.x", "lsfe.x", "sensitivity.limiting_magnitude", "rate.latency_ms",
                                 "rate.noise.x@2deg_s", "thermal.bias_coefficient.x", "thermal.hysteresis.y"})
        EXPECT_NE(std::find_if(figures.begin(), figures.end(),
                               [&](const ResultFigure &f) { return f.quantity == quantity; }),
                  figures.end())
            << quantity;
    EXPECT_LT(out.wall_s, 20.0);
}

} // namespace
} // namespace starbench
