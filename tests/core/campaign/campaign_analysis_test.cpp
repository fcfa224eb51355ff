#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/sim_world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>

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
        return recordOn(bench, parameters, RunOptions{}, {}, name, 0);
    }

    // Records like record(), with the lamp failing while each step of `failing` runs (no
    // retries), so that exactly those steps are skipped.
    std::unique_ptr<Session> recordSkipping(const PlanParameters &parameters, const std::set<int> &failing,
                                            const std::string &name)
    {
        std::shared_ptr<hal::sim::SimWorld> world;
        hal::Bench bench = hal::sim::makeSimulatedBench(hal::sim::idealConfig(), world);
        RunOptions options;
        options.max_retries = 0;
        RunObserver observer;
        observer.event = [&](const EventRecord &e) {
            for (int index : failing) {
                const std::string step = "step " + std::to_string(index) + " (";
                if (e.text.rfind(step, 0) == 0 && e.text.find(" started") != std::string::npos) {
                    hal::sim::FaultConfig faults;
                    faults.lamp_failure = true;
                    world->setFaults(faults);
                }
            }
            if (e.text.find(" skipped after ") != std::string::npos)
                world->setFaults({});
        };
        return recordOn(bench, parameters, options, observer, name, static_cast<int>(failing.size()));
    }

    std::unique_ptr<Session> recordOn(hal::Bench &bench, const PlanParameters &parameters, const RunOptions &options,
                                      const RunObserver &observer, const std::string &name, int skipped)
    {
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
        header.run_options_json = runOptionsToJson(options);
        std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / name).string(), header);
        RunDevices devices{*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
        Runner runner(plan_, devices, *session, options, observer);
        const RunSummary summary = runner.run();
        EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
        EXPECT_EQ(summary.steps_skipped, skipped);
        session->close();
        return session;
    }

    fs::path dir_;
    Plan plan_;
};

TEST_F(CampaignAnalysis, APartWithLessThanItsValidShareOfStepsIsIncomplete)
{
    PlanParameters p;
    p.procedure = Procedure::TeSingle;
    p.te_single.positions = 10;
    p.te_single.captures = 5;
    const auto session = recordSkipping(p, {3, 6}, "skips.starbench");
    const CampaignResult r = analyseSession(*session);
    ASSERT_EQ(r.completeness.size(), 1u);
    EXPECT_EQ(r.completeness[0].part, "te-single");
    EXPECT_EQ(r.completeness[0].planned, 10);
    EXPECT_EQ(r.completeness[0].done, 8);
    ASSERT_EQ(incompleteParts(r).size(), 1u);  // 80 % < 90 %
    EXPECT_TRUE(r.te_single.has_value()) << "the figures of the steps done are still there";
    const std::string json = campaignResultToJson(r, "1", "2026-01-01T00:00:00Z");
    EXPECT_NE(json.find("\"complete\": false"), std::string::npos) << json;

    AnalysisOptions lenient;
    applyAnalysisOption(lenient, "parts.min_valid_share=0.8");
    EXPECT_TRUE(incompleteParts(analyseSession(*session, lenient)).empty());
    EXPECT_THROW(applyAnalysisOption(lenient, "parts.min_valid_share=1.5"), std::invalid_argument);
}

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
    // Every figure states its level; the LSFE is there at 1 sigma (formula 12) and at 3 sigma,
    // exactly 3 times it, interval included.
    const std::vector<ResultFigure> figures = resultFigures(r);
    EXPECT_GE(figures.size(), 23u);
    const auto figure = [](const std::vector<ResultFigure> &all, const std::string &quantity) {
        for (const ResultFigure &f : all)
            if (f.quantity == quantity)
                return f;
        ADD_FAILURE() << "no figure " << quantity;
        return ResultFigure{};
    };
    EXPECT_EQ(figure(figures, "te_single.x").level, SigmaLevel::Three);
    EXPECT_EQ(figure(figures, "hsfe.y").level, SigmaLevel::Three);
    EXPECT_EQ(figure(figures, "bias.x").level, SigmaLevel::Mean);
    for (const char *axis : {"x", "y", "total"}) {
        const ResultFigure one = figure(figures, std::string("lsfe.") + axis);
        const ResultFigure three = figure(figures, std::string("lsfe_3sigma.") + axis);
        EXPECT_EQ(one.level, SigmaLevel::One) << axis;
        EXPECT_EQ(three.level, SigmaLevel::Three) << axis;
        EXPECT_EQ(three.value_arcsec, 3.0 * one.value_arcsec) << axis;
        EXPECT_EQ(three.interval_arcsec.lower, 3.0 * one.interval_arcsec.lower) << axis;
        EXPECT_EQ(three.interval_arcsec.upper, 3.0 * one.interval_arcsec.upper) << axis;
    }
    EXPECT_EQ(figure(figures, "lsfe.x").value_arcsec, r.lsfe->x.lsfe.inArcseconds());

    // The combination by hand from the part figures (formulas 14, 15), under both conventions:
    // by default every term at 3 sigma (the LSFE x 3), under the paper's its 1-sigma LSFE.
    const double te_x = figure(figures, "te_single.x").value_arcsec;
    const double te_y = figure(figures, "te_single.y").value_arcsec;
    const double hsfe_x = figure(figures, "hsfe.x").value_arcsec;
    const double hsfe_y = figure(figures, "hsfe.y").value_arcsec;
    const double lsfe_x = figure(figures, "lsfe.x").value_arcsec;
    const double lsfe_y = figure(figures, "lsfe.y").value_arcsec;
    EXPECT_GT(lsfe_x, 0.01);
    const auto rss = [](double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); };
    EXPECT_EQ(figure(figures, "combined.x").level, SigmaLevel::Three);
    EXPECT_NEAR(figure(figures, "combined.x").value_arcsec, rss(te_x, hsfe_x, 3.0 * lsfe_x), 1e-9);
    EXPECT_NEAR(figure(figures, "combined.y").value_arcsec, rss(te_y, hsfe_y, 3.0 * lsfe_y), 1e-9);
    EXPECT_NEAR(figure(figures, "n_star.x").value_arcsec, rss(te_x, hsfe_x, 3.0 * lsfe_x) / 3.0, 1e-9);
    EXPECT_EQ(figure(figures, "n_star.x").level, SigmaLevel::Three);

    AnalysisOptions paper;
    applyAnalysisOption(paper, "combination.convention=paper");
    EXPECT_EQ(paper.combination_convention, CombinationConvention::Paper);
    EXPECT_THROW(applyAnalysisOption(paper, "combination.convention=2sigma"), std::invalid_argument);
    const CampaignResult rp = analyseSession(*session, paper);
    const std::vector<ResultFigure> paper_figures = resultFigures(rp);
    EXPECT_EQ(figure(paper_figures, "combined.x").level, SigmaLevel::Mixed);
    EXPECT_EQ(figure(paper_figures, "n_star.y").level, SigmaLevel::Mixed);
    EXPECT_NEAR(figure(paper_figures, "combined.x").value_arcsec, rss(te_x, hsfe_x, lsfe_x), 1e-9);
    EXPECT_NEAR(figure(paper_figures, "combined.y").value_arcsec, rss(te_y, hsfe_y, lsfe_y), 1e-9);
    EXPECT_NEAR(figure(paper_figures, "n_star.y").value_arcsec, rss(te_y, hsfe_y, lsfe_y) / 3.0, 1e-9);
    EXPECT_EQ(figure(paper_figures, "lsfe.x").value_arcsec, lsfe_x) << "the parts do not depend on the convention";

    // A limit is a 3-sigma figure, compared with the LSFE's 3-sigma value: a limit between
    // the 1-sigma and the 3-sigma LSFE fails.
    const double between = 2.0 * lsfe_x;
    const CampaignResult limited = analyseSession(*session, {}, {{"lsfe.x", between}, {"hsfe.x", 100.0}});
    ASSERT_EQ(limited.checks.size(), 2u);
    for (const SpecificationCheck &c : limited.checks) {
        EXPECT_EQ(c.level, SigmaLevel::Three) << c.quantity;
        if (c.quantity == "lsfe.x") {
            EXPECT_FALSE(c.pass) << "the 3-sigma LSFE " << c.value_arcsec << " is above the limit " << between;
            EXPECT_EQ(c.value_arcsec, 3.0 * lsfe_x);
        } else {
            EXPECT_TRUE(c.pass);
            EXPECT_EQ(c.value_arcsec, hsfe_x);
        }
    }
    EXPECT_TRUE(analyseSession(*session, {}, {{"lsfe.x", 3.01 * lsfe_x}}).checks.at(0).pass);
    // Under the paper's mixed convention the combination has no 3-sigma value to compare.
    try {
        analyseSession(*session, paper, {{"combined.x", 10.0}});
        FAIL() << "a limit on a mixed-level figure was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("combination.convention=3sigma"), std::string::npos) << e.what();
    }

    // The JSON states each level and the convention; read back, the levels are the same.
    const std::string json = campaignResultToJson(rp, "1", "2026-01-01T00:00:00Z");
    EXPECT_NE(json.find("\"version\": 3"), std::string::npos);
    EXPECT_NE(json.find("\"convention\": \"paper\""), std::string::npos) << json;
    const StoredResult back = storedResultFromJson(json);
    ASSERT_EQ(back.figures.size(), paper_figures.size());
    for (std::size_t i = 0; i < back.figures.size(); ++i)
        EXPECT_EQ(back.figures[i].level, paper_figures[i].level) << back.figures[i].quantity;
    // A version-2 result has no levels: its LSFE reads as 1 sigma, its combination as mixed
    // (the only convention it had), its TE as 3 sigma.
    std::string v2 = json;
    v2.replace(v2.find("\"version\": 3"), 12, "\"version\": 2");
    for (std::size_t at = v2.find("\"sigma_level\""); at != std::string::npos; at = v2.find("\"sigma_level\""))
        v2.replace(at, 13, "\"not_stored\"");
    const StoredResult old = storedResultFromJson(v2);
    EXPECT_EQ(figure(old.figures, "lsfe.x").level, SigmaLevel::One);
    EXPECT_EQ(figure(old.figures, "combined.y").level, SigmaLevel::Mixed);
    EXPECT_EQ(figure(old.figures, "te_single.x").level, SigmaLevel::Three);
    EXPECT_EQ(figure(old.figures, "bias.y").level, SigmaLevel::Mean);
}

// Routes of 2 steps cannot carry HSFE's linear trend: HSFE is reported as not analysed with
// that reason, and so is the combination, while TE and LSFE keep their figures; the result
// is incomplete, and its JSON (since version 2) says which part failed and why.
TEST_F(CampaignAnalysis, APartThatCannotBeAnalysedIsReportedAndTheOthersKeepTheirFigures)
{
    PlanParameters p;
    p.procedure = Procedure::Acceptance;
    p.te_static.duration_s = 20.0;
    p.te_static.chunk_s = 10.0;
    p.te_single.positions = 4;
    p.te_single.captures = 20;
    p.hsfe.steps_per_route = 2;
    p.hsfe.captures_per_step = 3;
    p.lsfe.positions = 120;
    p.lsfe.captures = 3;
    const auto session = record(p, hal::sim::SimConfig{}, "short-routes.starbench");
    const CampaignResult r = analyseSession(*session);
    EXPECT_TRUE(r.te_single && r.te_static && r.lsfe);
    EXPECT_FALSE(r.hsfe.has_value());
    EXPECT_FALSE(r.budget.has_value());
    ASSERT_EQ(r.not_analysed.size(), 2u);
    EXPECT_EQ(r.not_analysed[0].part, "hsfe");
    EXPECT_NE(r.not_analysed[0].reason.find("has 2 steps; a trend of order 1 needs at least 3"), std::string::npos)
        << r.not_analysed[0].reason;
    EXPECT_EQ(r.not_analysed[1].part, "combination");
    EXPECT_NE(r.not_analysed[1].reason.find("HSFE X, HSFE Y"), std::string::npos) << r.not_analysed[1].reason;
    EXPECT_TRUE(incompleteParts(r).empty()) << "every step was done";
    EXPECT_TRUE(resultIsIncomplete(r));

    const std::string json = campaignResultToJson(r, "1", "2026-01-01T00:00:00Z");
    EXPECT_NE(json.find("\"version\": 3"), std::string::npos) << json;
    EXPECT_NE(json.find("\"complete\": false"), std::string::npos) << json;
    const StoredResult back = storedResultFromJson(json);
    ASSERT_EQ(back.not_analysed.size(), 2u);
    EXPECT_EQ(back.not_analysed[0].part, "hsfe");
    EXPECT_EQ(back.not_analysed[0].reason, r.not_analysed[0].reason);
    EXPECT_EQ(back.figures.size(), resultFigures(r).size());
    EXPECT_FALSE(back.figures.empty());

    // A version-1 result is still read: it had no parts that failed.
    std::string v1 = json;
    v1.replace(v1.find("\"version\": 3"), 12, "\"version\": 1");
    EXPECT_TRUE(storedResultFromJson(v1).not_analysed.empty());
}

} // namespace
} // namespace starbench
