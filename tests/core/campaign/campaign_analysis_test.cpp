#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"
#include "core/campaign/run_preparation.h"
#include "core/geometry/star_geometry.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/sim_world.h"

#include <Eigen/Dense>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

namespace starbench {
namespace {

namespace fs = std::filesystem;

// Every part of an acceptance run, in a few thousand captures.
PlanParameters smallAcceptance(int hsfe_steps_per_route)
{
    PlanParameters p;
    p.procedure = Procedure::Acceptance;
    p.te_static.duration_s = 20.0;
    p.te_static.chunk_s = 10.0;
    p.te_single.positions = 4;
    p.te_single.captures = 20;
    p.hsfe.steps_per_route = hsfe_steps_per_route;
    p.hsfe.captures_per_step = 3;
    p.lsfe.positions = 120;
    p.lsfe.captures = 3;
    return p;
}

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
        observer.event = [&](const RunEvent &e) {
            const bool fails = std::find(failing.begin(), failing.end(), e.step_index) != failing.end();
            if (e.kind == RunEventKind::StepStarted && fails) {
                hal::sim::FaultConfig faults;
                faults.lamp_failure = true;
                world->setFaults(faults);
            }
            if (e.kind == RunEventKind::StepSkipped)
                world->setFaults({});
        };
        return recordOn(bench, parameters, options, observer, name, static_cast<int>(failing.size()));
    }

    std::unique_ptr<Session> recordOn(hal::Bench &bench, const PlanParameters &parameters, const RunOptions &options,
                                      const RunObserver &observer, const std::string &name, int skipped)
    {
        const PlanInstrument instrument = planInstrumentOf(bench);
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
    // Invalid, prominently: named at the top of the result, and the unit has not passed.
    const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
    const QJsonArray invalid = root.value("invalid_parts").toArray();
    ASSERT_EQ(invalid.size(), 1);
    EXPECT_EQ(invalid[0].toObject().value("part").toString(), QStringLiteral("te-single"));
    EXPECT_EQ(invalid[0].toObject().value("done_steps").toInt(), 8);
    EXPECT_DOUBLE_EQ(invalid[0].toObject().value("min_valid_share").toDouble(), 0.9);
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::Incomplete);
    // The TE took the recorded readback at every position it analysed.
    const QJsonObject reference =
        root.value("details").toObject().value("table_reference").toObject().value("te_single").toObject();
    EXPECT_EQ(reference.value("reference").toString(), QStringLiteral("readback"));
    EXPECT_EQ(reference.value("capture_readback_steps").toInt(), 8);
    EXPECT_EQ(reference.value("commanded_steps").toInt(), 0);

    AnalysisOptions commanded;
    applyAnalysisOption(commanded, "te.reference=commanded");
    const CampaignResult rc = analyseSession(*session, commanded);
    ASSERT_TRUE(rc.te_reference.has_value());
    EXPECT_EQ(rc.te_reference->option, TableReference::Commanded);
    EXPECT_EQ(rc.te_reference->commanded_steps, 8);
    EXPECT_EQ(rc.te_reference->describe(), "commanded (the plan's angles at 8 steps)");
    EXPECT_THROW(applyAnalysisOption(commanded, "hsfe.reference=encoder"), std::invalid_argument);
    EXPECT_THROW(applyAnalysisOption(commanded, "te.readback_window=4"), std::invalid_argument);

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
    const PlanParameters p = smallAcceptance(12);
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
    EXPECT_NE(json.find("\"version\": 4"), std::string::npos);
    // The LSFE's camera: every estimate with its standard error, the principal point's
    // treatment, the largest correlations and the condition number.
    for (const char *field : {"\"camera\"", "\"principal_point_mode\": \"auto\"", "\"principal_point_estimated\": false",
                              "\"principal_point_rotation_correlation\"", "\"std_error\"", "\"rotation_z\"",
                              "\"largest_correlations\"", "\"condition_number\"", "\"surface_kurtosis\"",
                              "\"between_position_sd_x_px\"", "\"interval_degrees_of_freedom_x\""})
        EXPECT_NE(json.find(field), std::string::npos) << field;
    // A version-3 result still reads, with its levels.
    std::string v3 = json;
    v3.replace(v3.find("\"version\": 4"), 12, "\"version\": 3");
    EXPECT_EQ(storedResultFromJson(v3).figures.size(), paper_figures.size());
    EXPECT_NE(json.find("\"convention\": \"paper\""), std::string::npos) << json;
    const StoredResult back = storedResultFromJson(json);
    ASSERT_EQ(back.figures.size(), paper_figures.size());
    for (std::size_t i = 0; i < back.figures.size(); ++i)
        EXPECT_EQ(back.figures[i].level, paper_figures[i].level) << back.figures[i].quantity;
    // A version-2 result has no levels: its LSFE reads as 1 sigma, its combination as mixed
    // (the only convention it had), its TE as 3 sigma.
    std::string v2 = json;
    v2.replace(v2.find("\"version\": 4"), 12, "\"version\": 2");
    for (std::size_t at = v2.find("\"sigma_level\""); at != std::string::npos; at = v2.find("\"sigma_level\""))
        v2.replace(at, 13, "\"not_stored\"");
    const StoredResult old = storedResultFromJson(v2);
    EXPECT_EQ(figure(old.figures, "lsfe.x").level, SigmaLevel::One);
    EXPECT_EQ(figure(old.figures, "combined.y").level, SigmaLevel::Mixed);
    EXPECT_EQ(figure(old.figures, "te_single.x").level, SigmaLevel::Three);
    EXPECT_EQ(figure(old.figures, "bias.y").level, SigmaLevel::Mean);
}

// The figures are named for what they are: the mean error angle is not a bias and takes no
// limit (bias.total, its former name, is refused naming the replacements), the bias of the
// total direction is the bias vector's length, the total-angle LSFE is a magnitude, and
// the roll is a model of a stated star layout with no interval; the layout can come from
// a file, and the combination then matches the hand computation on its stars.
TEST_F(CampaignAnalysis, FiguresAreNamedForWhatTheyAreAndTheRollStatesItsLayout)
{
    const PlanParameters p = smallAcceptance(12);
    const auto session = record(p, hal::sim::SimConfig{}, "names.starbench");
    const CampaignResult r = analyseSession(*session);
    ASSERT_TRUE(r.lsfe && r.budget);
    const std::vector<ResultFigure> figures = resultFigures(r);
    const auto find = [](const std::vector<ResultFigure> &all, const std::string &quantity) -> const ResultFigure * {
        for (const ResultFigure &f : all)
            if (f.quantity == quantity)
                return &f;
        return nullptr;
    };
    EXPECT_EQ(find(figures, "bias.total"), nullptr);
    const ResultFigure *mean_angle = find(figures, "lsfe.mean_angle");
    ASSERT_NE(mean_angle, nullptr);
    EXPECT_EQ(mean_angle->level, SigmaLevel::Mean);
    EXPECT_TRUE(mean_angle->magnitude);
    EXPECT_EQ(mean_angle->label, "mean error angle (magnitude)");
    EXPECT_NE(mean_angle->ecss_term, "bias");
    EXPECT_EQ(mean_angle->value_arcsec, r.lsfe->total.bias.inArcseconds());
    const ResultFigure *bias_vector = find(figures, "bias.vector");
    ASSERT_NE(bias_vector, nullptr);
    EXPECT_TRUE(bias_vector->magnitude);
    EXPECT_EQ(bias_vector->ecss_term, "bias");
    EXPECT_DOUBLE_EQ(bias_vector->value_arcsec,
                     std::hypot(r.lsfe->x.bias.inArcseconds(), r.lsfe->y.bias.inArcseconds()));
    EXPECT_TRUE(find(figures, "lsfe.total")->magnitude);
    EXPECT_TRUE(find(figures, "lsfe_3sigma.total")->magnitude);
    EXPECT_NE(find(figures, "lsfe.total")->label.find("magnitude"), std::string::npos);
    EXPECT_FALSE(find(figures, "lsfe.x")->magnitude);
    EXPECT_FALSE(find(figures, "bias.x")->magnitude);

    // An unbiased sensor: the mean error angle is the noise's size, far from zero, while the
    // bias is not; a limit on the bias between the two passes.
    EXPECT_LT(bias_vector->value_arcsec, 0.1 * mean_angle->value_arcsec);
    const CampaignResult unbiased = analyseSession(*session, {}, {{"bias.vector", 0.5 * mean_angle->value_arcsec}});
    ASSERT_EQ(unbiased.checks.size(), 1u);
    EXPECT_TRUE(unbiased.checks[0].pass);
    EXPECT_EQ(unbiased.checks[0].level, SigmaLevel::Mean);
    for (const char *refused : {"bias.total", "lsfe.mean_angle"}) {
        try {
            analyseSession(*session, {}, {{refused, 1.0}});
            ADD_FAILURE() << refused << " took a limit";
        } catch (const std::invalid_argument &e) {
            const std::string why = e.what();
            EXPECT_NE(why.find("bias.vector"), std::string::npos) << why;
            if (std::string(refused) == "bias.total") {
                EXPECT_NE(why.find("lsfe.mean_angle"), std::string::npos) << why;
            }
        }
    }

    // The roll: a model of the stated layout, no interval, no ECSS term of a measured total.
    const ResultFigure *z = find(figures, "n_star.z");
    ASSERT_NE(z, nullptr);
    EXPECT_TRUE(z->model_based);
    EXPECT_FALSE(z->has_interval);
    EXPECT_EQ(z->label, "9 stars Z (model)");
    EXPECT_NE(z->ecss_term, "total (TE + HSFE + LSFE)");
    EXPECT_NE(z->model.find("9 stars uniform over the field (seed 1)"), std::string::npos) << z->model;
    EXPECT_FALSE(find(figures, "n_star.x")->model_based);
    const std::string json = campaignResultToJson(r, "1", "2026-01-01T00:00:00Z");
    EXPECT_NE(json.find("\"source\": \"uniform\""), std::string::npos) << json;
    const StoredResult back = storedResultFromJson(json);
    EXPECT_TRUE(find(back.figures, "n_star.z")->model_based);
    EXPECT_EQ(find(back.figures, "n_star.z")->model, z->model);
    EXPECT_FALSE(find(back.figures, "n_star.z")->has_interval);
    EXPECT_TRUE(find(back.figures, "lsfe.total")->magnitude);

    // A version-2 result's "bias total angle" reads as the mean error angle it was, and its
    // geometry roll as a model without an interval.
    std::string v2 = json;
    v2.replace(v2.find("\"version\": 4"), 12, "\"version\": 2");
    v2.replace(v2.find("\"lsfe.mean_angle\""), 17, "\"bias.total\"");
    const StoredResult old = storedResultFromJson(v2);
    ASSERT_NE(find(old.figures, "lsfe.mean_angle"), nullptr);
    EXPECT_EQ(find(old.figures, "lsfe.mean_angle")->label, "mean error angle (magnitude)");
    EXPECT_EQ(find(old.figures, "bias.total"), nullptr);
    EXPECT_TRUE(find(old.figures, "n_star.z")->model_based);

    // The layout from a file: the assumed 13-star pattern of the static simulator, given by
    // direction vectors. The combination uses its 13 stars, and the roll is the q-method
    // covariance of those stars, by hand.
    const std::vector<Eigen::Vector3d> pattern = thirteenStarGeometry(Angle::degrees(20.0));
    std::string text = R"({"schema": "starbench.star_layout", "version": 1, "name": "13-star pattern", "stars": [)";
    for (std::size_t i = 0; i < pattern.size(); ++i)
        text += (i ? ", [" : "[") + std::to_string(pattern[i].x()) + ", " + std::to_string(pattern[i].y()) + ", "
                + std::to_string(pattern[i].z()) + "]";
    text += "]}";
    const fs::path file = dir_ / "layout.json";
    std::ofstream(file) << text;
    AnalysisOptions from_file;
    applyAnalysisOption(from_file, "combination.star_layout=" + file.string());
    const CampaignResult rf = analyseSession(*session, from_file);
    ASSERT_TRUE(rf.budget);
    EXPECT_EQ(rf.budget->star_count, 13);
    const std::vector<ResultFigure> file_figures = resultFigures(rf);
    ASSERT_NE(find(file_figures, "n_star.z"), nullptr);
    EXPECT_EQ(find(file_figures, "n_star.z")->label, "13 stars Z (model)");
    EXPECT_NE(find(file_figures, "n_star.z")->model.find("13 stars of 13-star pattern"), std::string::npos);
    // By hand: the isotropic single-star error times sqrt(P_zz), P = (sum (I - v v^T))^-1
    // over the file's directions (6 decimals, normalised).
    Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d &d : pattern) {
        const Eigen::Vector3d v = Eigen::Vector3d(std::stod(std::to_string(d.x())), std::stod(std::to_string(d.y())),
                                                  std::stod(std::to_string(d.z())))
                                      .normalized();
        information += Eigen::Matrix3d::Identity() - v * v.transpose();
    }
    const double cx = find(file_figures, "combined.x")->value_arcsec;
    const double cy = find(file_figures, "combined.y")->value_arcsec;
    const double z_by_hand = std::sqrt(0.5 * (cx * cx + cy * cy)) * std::sqrt(information.inverse()(2, 2));
    EXPECT_NEAR(find(file_figures, "n_star.z")->value_arcsec, z_by_hand, 1e-9 * z_by_hand);
    EXPECT_NEAR(find(file_figures, "n_star.x")->value_arcsec,
                find(file_figures, "combined.x")->value_arcsec / std::sqrt(13.0), 1e-9);
    EXPECT_NE(campaignResultToJson(rf, "1", "2026-01-01T00:00:00Z").find("\"name\": \"13-star pattern\""),
              std::string::npos);
    for (const auto &[name, value] : describeAnalysisOptions(from_file))
        if (name == "combination.star_layout") {
            EXPECT_EQ(value, file.string());
        }

    const fs::path one = dir_ / "one.json";
    std::ofstream(one) << R"({"schema": "starbench.star_layout", "version": 1, "stars": [[0, 0]]})";
    AnalysisOptions refused;
    EXPECT_THROW(applyAnalysisOption(refused, "combination.star_layout=" + one.string()), std::invalid_argument);
    const fs::path behind = dir_ / "behind.json";
    std::ofstream(behind) << R"({"schema": "starbench.star_layout", "version": 1, "stars": [[0, 0], [0.1, 0, -1]]})";
    EXPECT_THROW(applyAnalysisOption(refused, "combination.star_layout=" + behind.string()), std::invalid_argument);
}

// Routes of 2 steps cannot carry HSFE's linear trend: HSFE is reported as not analysed with
// that reason, and so is the combination, while TE and LSFE keep their figures; the result
// is incomplete, and its JSON (since version 2) says which part failed and why.
TEST_F(CampaignAnalysis, APartThatCannotBeAnalysedIsReportedAndTheOthersKeepTheirFigures)
{
    const PlanParameters p = smallAcceptance(2);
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
    EXPECT_NE(json.find("\"version\": 4"), std::string::npos) << json;
    EXPECT_NE(json.find("\"complete\": false"), std::string::npos) << json;
    const StoredResult back = storedResultFromJson(json);
    ASSERT_EQ(back.not_analysed.size(), 2u);
    EXPECT_EQ(back.not_analysed[0].part, "hsfe");
    EXPECT_EQ(back.not_analysed[0].reason, r.not_analysed[0].reason);
    EXPECT_EQ(back.figures.size(), resultFigures(r).size());
    EXPECT_FALSE(back.figures.empty());

    // A version-1 result is still read: it had no parts that failed.
    std::string v1 = json;
    v1.replace(v1.find("\"version\": 4"), 12, "\"version\": 1");
    EXPECT_TRUE(storedResultFromJson(v1).not_analysed.empty());
}

// The reviewer re-applies every option as described: each described value, defaults
// included (an option left out reads "none"), is taken back unchanged.
TEST(AnalysisOptionsText, everyDescribedOptionIsTakenBackAsItReads)
{
    AnalysisOptions defaults;
    const auto described = describeAnalysisOptions(defaults);
    ASSERT_FALSE(described.empty());
    AnalysisOptions reapplied;
    for (const auto &[name, value] : described) {
        EXPECT_NO_THROW(applyAnalysisOption(reapplied, name + "=" + value)) << name << "=" << value;
    }
    EXPECT_EQ(describeAnalysisOptions(reapplied), described);
    const auto text = [&](const std::string &name) {
        for (const auto &[n, v] : describeAnalysisOptions(reapplied))
            if (n == name)
                return v;
        return std::string("(missing)");
    };
    EXPECT_EQ(text("sensitivity.psf_sigma_px"), "none");
    applyAnalysisOption(reapplied, "sensitivity.psf_sigma_px=0.8");
    EXPECT_EQ(text("sensitivity.psf_sigma_px"), "0.800000");
    EXPECT_THROW(applyAnalysisOption(reapplied, "sensitivity.psf_sigma_px=0"), std::invalid_argument);
}

} // namespace
} // namespace starbench
