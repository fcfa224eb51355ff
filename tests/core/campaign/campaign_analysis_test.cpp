#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

class CampaignAnalysis : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-campaign-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Records a plan on a simulated bench into a new session and closes it.
    std::unique_ptr<Session> record(const PlanParameters &parameters, const hal::sim::SimConfig &config,
                                    const std::string &name)
    {
        hal::Bench bench = hal::sim::makeSimulatedBench(config);
        PlanInstrument instrument;
        const hal::SensorInfo info = bench.star_sensor->info();
        instrument.width_px = info.width_px;
        instrument.height_px = info.height_px;
        instrument.field_of_view_deg = info.field_of_view_deg;
        instrument.limits = bench.turntable->limits();
        plan_ = buildPlan(parameters, instrument);
        SessionHeader header;
        header.procedure = procedureName(parameters.procedure);
        header.plan_json = planToJson(plan_);
        header.bench_json = "{}";
        header.run_options_json = runOptionsToJson(RunOptions{});
        std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / name).string(), header);
        RunDevices devices{*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
        Runner runner(plan_, devices, *session, RunOptions{});
        const RunSummary summary = runner.run();
        EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
        session->close();
        return session;
    }

    fs::path dir_;
    Plan plan_;
};

TEST_F(CampaignAnalysis, TeSingleOnNoisyBenchMatchesTheCentroidSpread)
{
    PlanParameters p;
    p.procedure = Procedure::TeSingle;
    p.te_single.positions = 6;
    p.te_single.captures = 40;
    hal::sim::SimConfig config;  // the default noisy sensor
    config.turntable.jitter_rms_arcsec = 0.0;
    const auto session = record(p, config, "te.starbench");
    const CampaignResult r = analyseSession(*session);
    ASSERT_TRUE(r.te_single.has_value());
    EXPECT_FALSE(r.hsfe.has_value());
    EXPECT_FALSE(r.budget.has_value());
    ASSERT_EQ(r.te_positions.size(), 6u);
    EXPECT_EQ(r.te_positions[0].samples, 40);
    // A magnitude-6 star of the default profile: a few thousandths of a pixel of noise.
    EXPECT_GT(r.te_single->mean_sigma_x_px, 0.002);
    EXPECT_LT(r.te_single->mean_sigma_x_px, 0.05);
    for (const TePositionSummary &s : r.te_positions) {
        EXPECT_NEAR(s.mean_x_px, s.expected_x_px, 0.5);
        EXPECT_NEAR(s.mean_y_px, s.expected_y_px, 0.5);
    }
}

TEST_F(CampaignAnalysis, SpecificationLimitsPassAndFailAndJsonRoundTrips)
{
    PlanParameters p;
    p.procedure = Procedure::TeSingle;
    p.te_single.positions = 3;
    p.te_single.captures = 20;
    const auto session = record(p, hal::sim::SimConfig{}, "spec.starbench");
    const CampaignResult loose = analyseSession(*session, {}, {{"te_single.x", 100.0}});
    ASSERT_EQ(loose.checks.size(), 1u);
    EXPECT_TRUE(loose.checks[0].pass);
    const CampaignResult tight = analyseSession(*session, {}, {{"te_single.x", 1e-6}});
    ASSERT_EQ(tight.checks.size(), 1u);
    EXPECT_FALSE(tight.checks[0].pass);
    EXPECT_EQ(tight.checks[0].ecss_term, "temporal noise");
    EXPECT_THROW(analyseSession(*session, {}, {{"no_such.q", 1.0}}), std::invalid_argument);

    const StoredResult back = storedResultFromJson(campaignResultToJson(tight, "9.9", "2026-01-01T00:00:00Z"));
    EXPECT_EQ(back.procedure, "te-single");
    EXPECT_EQ(back.software_version, "9.9");
    ASSERT_EQ(back.figures.size(), resultFigures(tight).size());
    EXPECT_DOUBLE_EQ(back.figures[0].value_arcsec, resultFigures(tight)[0].value_arcsec);
    ASSERT_EQ(back.checks.size(), 1u);
    EXPECT_FALSE(back.checks[0].pass);
    EXPECT_THROW(storedResultFromJson("{\"schema\":\"other\"}"), std::invalid_argument);
    EXPECT_THROW(storedResultFromJson("not json"), std::invalid_argument);
}

TEST_F(CampaignAnalysis, AnalysisOptionsChangeTheResultAndBadOptionsAreNamed)
{
    AnalysisOptions options;
    applyAnalysisOption(options, "hsfe.trend_order=2");
    EXPECT_EQ(options.hsfe.trend_order, 2);
    applyAnalysisOption(options, "lsfe.estimate_camera=false");
    EXPECT_FALSE(options.lsfe.estimate_camera);
    try {
        applyAnalysisOption(options, "hsfe.trend_ordr=2");
        FAIL() << "unknown option accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("hsfe.trend_ordr"), std::string::npos);
    }
    EXPECT_THROW(applyAnalysisOption(options, "hsfe.trend_order=two"), std::invalid_argument);
    EXPECT_THROW(applyAnalysisOption(options, "te.confidence_level=1.5"), std::invalid_argument);
    EXPECT_THROW(applyAnalysisOption(options, "novalue"), std::invalid_argument);
}

TEST_F(CampaignAnalysis, HsfeAndLsfeOnDistortedBenchAndTheirCombination)
{
    PlanParameters p;
    p.procedure = Procedure::Acceptance;
    p.te_static.duration_s = 20.0;
    p.te_static.chunk_s = 10.0;
    p.te_single.positions = 4;
    p.te_single.captures = 20;
    p.hsfe.steps_per_route = 12;
    p.hsfe.captures_per_step = 3;
    p.lsfe.positions = 120;
    p.lsfe.captures = 3;
    hal::sim::SimConfig config;
    config.optics.distortion_k1 = 2e-3;
    const auto session = record(p, config, "acceptance.starbench");
    const CampaignResult r = analyseSession(*session);
    ASSERT_TRUE(r.te_single && r.te_static && r.hsfe && r.lsfe && r.budget);
    EXPECT_EQ(r.hsfe->routes.size(), 6u);
    ASSERT_TRUE(r.hsfe->x && r.hsfe->y);
    EXPECT_EQ(r.lsfe->position_count, 120);
    EXPECT_GT(r.te_static->sample_count, 90);
    // The combination is the RSS of its terms (formula 14).
    const double te = r.te_single->three_sigma.x.inArcseconds();
    const double hsfe = r.hsfe->x->three_sigma.inArcseconds();
    const double lsfe = r.lsfe->x.lsfe.inArcseconds();
    EXPECT_NEAR(r.budget->single_star.x.three_sigma.inArcseconds(), std::sqrt(te * te + hsfe * hsfe + lsfe * lsfe), 1e-9);
    EXPECT_GT(lsfe, 0.01);
    const std::vector<ResultFigure> figures = resultFigures(r);
    EXPECT_GE(figures.size(), 20u);
}

} // namespace
} // namespace starbench
