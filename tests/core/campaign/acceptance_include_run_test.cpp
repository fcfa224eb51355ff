// An acceptance run that includes the sensitivity ladder (acceptance.include) records and
// analyses it as the sensitivity procedure alone does, on the simulated bench (virtual
// clock).
//
// The figures are not bit-equal: the simulator draws every frame's noise from one stream
// along the session, so the method's four parts before the ladder leave it at another
// point of the stream and the ladder's captures see other noise. What is the same is the
// plan of the ladder (magnitudes, positions, captures), the detections at the bright rungs
// (every capture), the flux the bound scales from, the bound itself to that flux's
// estimate, and the statistics: the limiting magnitude within 0.3 mag (the two
// interpolations of 3 x 60 Bernoulli trials a rung), the NEA within 25 % at each fully
// detected rung (each a spread of 177 degrees of freedom, 5.3 % each, 7.5 % for the
// ratio: 25 % is over three of its sigmas) and within 6 % over all of them.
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
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

hal::sim::SimConfig noisyBench()
{
    hal::sim::SimConfig c = hal::sim::idealConfig();
    c.detector.shot_noise = true;
    c.detector.read_noise_e = 5.0;
    c.detector.background_e_per_s = 200.0;
    c.spot.psf_sigma_x_px = 0.8;
    c.spot.psf_sigma_y_px = 0.8;
    c.exposure_ms = 100.0;
    return c;
}

class AcceptanceIncludeRun : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-acceptance-include-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    CampaignResult runAndAnalyse(const PlanParameters &parameters, const std::string &name)
    {
        hal::Bench bench = hal::sim::makeSimulatedBench(noisyBench());
        const Plan plan = buildPlan(parameters, planInstrumentOf(bench));
        EXPECT_TRUE(dryRun(plan).ok);
        RunOptions options;
        options.estimator = CentroidEstimator::GaussianFit;
        SessionHeader header;
        header.procedure = procedureName(parameters.procedure);
        header.plan_json = planToJson(plan);
        header.bench_json = "{}";
        header.run_options_json = runOptionsToJson(options);
        std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / name).string(), header);
        Runner runner(plan, prepareRunDevices(bench, plan), *session, options);
        const RunSummary summary = runner.run();
        EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
        session->close();
        AnalysisOptions analysis;
        applyAnalysisOption(analysis, "sensitivity.psf_sigma_px=0.8");
        applyAnalysisOption(analysis, "sensitivity.pixel_noise_e=" + std::to_string(std::sqrt(20.0 + 25.0)));
        return analyseSession(*session, analysis);
    }

    fs::path dir_;
};

TEST_F(AcceptanceIncludeRun, theIncludedLadderGivesTheFiguresOfTheLadderAlone)
{
    PlanParameters alone;
    alone.procedure = Procedure::Sensitivity;
    alone.seed = 11;
    alone.sensitivity = {7.0, 11.0, 0.5, 3, 0.6, 60};
    PlanParameters acceptance = alone;
    acceptance.procedure = Procedure::Acceptance;
    acceptance.acceptance_include = {Procedure::Sensitivity};
    acceptance.te_static = {20.0, 5.0, 10.0};
    acceptance.te_single.positions = 4;
    acceptance.te_single.captures = 10;
    acceptance.hsfe.steps_per_route = 6;
    acceptance.hsfe.captures_per_step = 3;
    acceptance.lsfe.positions = 30;
    acceptance.lsfe.captures = 3;

    const CampaignResult a = runAndAnalyse(alone, "alone.starbench");
    const CampaignResult b = runAndAnalyse(acceptance, "acceptance.starbench");
    ASSERT_TRUE(a.sensitivity);
    ASSERT_TRUE(b.sensitivity) << (b.not_analysed.empty() ? "" : b.not_analysed.front().reason);
    EXPECT_TRUE(b.te_single && b.hsfe && b.lsfe) << "the method's four are analysed beside it";
    const SensitivityResult &s = *a.sensitivity;
    const SensitivityResult &t = *b.sensitivity;
    ASSERT_EQ(s.magnitudes.size(), 9u);
    ASSERT_EQ(t.magnitudes.size(), s.magnitudes.size());
    EXPECT_EQ(t.positions, s.positions);
    EXPECT_EQ(t.pixel_angle_arcsec, s.pixel_angle_arcsec);
    EXPECT_EQ(t.reference_magnitude, s.reference_magnitude);
    EXPECT_NEAR(t.reference_electrons / s.reference_electrons, 1.0, 0.02);
    ASSERT_TRUE(s.limiting_magnitude && t.limiting_magnitude) << s.limiting_note << " / " << t.limiting_note;
    EXPECT_NEAR(*t.limiting_magnitude, *s.limiting_magnitude, 0.3);
    double ratio_sum = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < s.magnitudes.size(); ++i) {
        const SensitivityAtMagnitude &m = s.magnitudes[i], &n = t.magnitudes[i];
        SCOPED_TRACE("magnitude " + std::to_string(m.magnitude));
        EXPECT_EQ(n.magnitude, m.magnitude);
        EXPECT_EQ(n.trials, m.trials);
        if (m.detected < m.trials || n.detected < n.trials)
            continue;
        EXPECT_NEAR(n.bound_x_px / m.bound_x_px, 1.0, 0.02);
        EXPECT_NEAR(n.nea_x_px / m.nea_x_px, 1.0, 0.25);
        EXPECT_NEAR(n.nea_y_px / m.nea_y_px, 1.0, 0.25);
        ratio_sum += n.nea_x_px / m.nea_x_px + n.nea_y_px / m.nea_y_px;
        compared += 2;
    }
    ASSERT_GE(compared, 6);
    EXPECT_NEAR(ratio_sum / compared, 1.0, 0.06);
    std::printf("limiting magnitude %.3f alone, %.3f in acceptance; NEA ratio %.4f over %d axes of fully detected "
                "rungs\n",
                *s.limiting_magnitude, *t.limiting_magnitude, ratio_sum / compared, compared);
    // Its figures, and so its limits, are the procedure's own.
    const std::vector<ResultFigure> figures = resultFigures(b);
    EXPECT_NE(std::find_if(figures.begin(), figures.end(),
                           [](const ResultFigure &f) { return f.quantity == "sensitivity.limiting_magnitude"; }),
              figures.end());
}

} // namespace
} // namespace starbench
