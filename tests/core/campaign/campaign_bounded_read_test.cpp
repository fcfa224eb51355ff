#include "core/analysis/lsfe.h"
#include "core/analysis/temporal_error.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_parts.h"
#include "core/campaign/run_preparation.h"
#include "core/geometry/camera_model.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>

// The analysis reads a session one step at a time and keeps only the usable centroids.
// These tests recompute each part from the whole records (Session::allCaptures), the
// way the analysis read them before, and require the same figures to the bit.
namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool usable(const CaptureRecord &c)
{
    return (c.flags & kCaptureLost) == 0 && std::isfinite(c.x_px) && std::isfinite(c.y_px);
}

// The usable centroids of each step, from the whole records.
std::map<int, std::vector<CentroidSample>> centroidsFromWholeRecords(const Session &session)
{
    std::map<int, std::vector<CentroidSample>> out;
    for (const CaptureRecord &c : session.allCaptures())
        if (usable(c))
            out[c.step_index].push_back({c.x_px, c.y_px});
    return out;
}

// The mean table readback of each step's usable captures, from the whole records: the
// position HSFE and LSFE take by default.
std::map<int, TableAngles> readbackFromWholeRecords(const Session &session)
{
    std::map<int, std::pair<double, double>> sums;
    std::map<int, int> counts;
    for (const CaptureRecord &c : session.allCaptures())
        if (usable(c)) {
            sums[c.step_index].first += c.readback_rotation_deg;
            sums[c.step_index].second += c.readback_tilt_deg;
            ++counts[c.step_index];
        }
    std::map<int, TableAngles> out;
    for (const auto &[index, sum] : sums)
        out.emplace(index, TableAngles{Angle::degrees(sum.first / counts[index]), Angle::degrees(sum.second / counts[index])});
    return out;
}

class CampaignBoundedRead : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-bounded-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }


    std::unique_ptr<Session> create(const Plan &plan, const std::string &name)
    {
        SessionHeader header;
        header.procedure = procedureName(plan.parameters.procedure);
        header.plan_json = planToJson(plan);
        header.bench_json = "{}";
        header.run_options_json = runOptionsToJson(RunOptions{});
        return makeSqliteSessionStorage()->create((dir_ / name).string(), header);
    }

    fs::path dir_;
};

// Lost captures of every kind (flagged with NaN, NaN without the flag, flagged with a
// finite centroid), a skipped step and a step left with one centroid.
TEST_F(CampaignBoundedRead, teSingleWithLostCapturesAndSkippedStepsMatchesTheWholeRecords)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(hal::sim::idealConfig());
    PlanParameters p;
    p.procedure = Procedure::TeSingle;
    p.te_single.positions = 8;
    p.te_single.captures = 6;
    const Plan plan = buildPlan(p, planInstrumentOf(bench));
    auto session = create(plan, "te.starbench");
    for (const PlanStep &step : plan.steps) {
        StepRecords records;
        records.outcome.step_index = step.index;
        records.outcome.status = step.index == 2 ? StepStatus::Skipped : StepStatus::Done;
        if (step.index != 2) {
            for (int k = 0; k < step.captures; ++k) {
                CaptureRecord c;
                c.step_index = step.index;
                c.capture_index = k;
                c.x_px = step.expected_x_px + 0.03 * std::sin(7.0 * step.index + 1.3 * k);
                c.y_px = step.expected_y_px + 0.02 * std::cos(5.0 * step.index + 2.1 * k);
                c.energy_adu = 5000.0 + k;
                records.captures.push_back(c);
            }
        }
        if (step.index == 3) {
            records.captures[1].flags = kCaptureLost;
            records.captures[1].x_px = records.captures[1].y_px = kNaN;
        }
        if (step.index == 4)
            records.captures[2].x_px = kNaN;
        if (step.index == 5)
            records.captures[0].flags = kCaptureLost;
        if (step.index == 6)
            for (int k = 1; k < step.captures; ++k)
                records.captures[static_cast<std::size_t>(k)].flags = kCaptureLost;
        session->commitStep(records);
    }
    session->close();

    const CampaignResult r = analyseSession(*session);
    ASSERT_TRUE(r.te_single.has_value());
    // Written without a readback: the table's motion is not taken out, and the result says so.
    EXPECT_EQ(r.notes, (std::vector<std::string>{"te-single: 1 steps skipped or failed, left out (steps 2)",
                                                 "te-single: step 6 has fewer than 2 centroids, left out",
                                                 "te-single: 6 of 6 positions have no readback with every "
                                                 "capture; the table's motion is not taken out there"}));
    ASSERT_TRUE(r.te_reference.has_value());
    EXPECT_EQ(r.te_reference->commanded_steps, 6);
    ASSERT_EQ(r.completeness.size(), 1u);
    EXPECT_EQ(r.completeness[0].planned, 8);
    EXPECT_EQ(r.completeness[0].done, 7);

    const std::map<int, std::vector<CentroidSample>> whole = centroidsFromWholeRecords(*session);
    std::vector<std::vector<CentroidSample>> series;
    for (int index : {0, 1, 3, 4, 5, 7})
        series.push_back(whole.at(index));
    const SingleStarTemporalError expected =
        temporalErrorFromPositions(series, pixelScaleOf(plan.instrument), AnalysisOptions{}.te_single);
    EXPECT_EQ(r.te_single->sigma_x_px, expected.sigma_x_px);
    EXPECT_EQ(r.te_single->sigma_y_px, expected.sigma_y_px);
    EXPECT_EQ(r.te_single->three_sigma.x.inArcseconds(), expected.three_sigma.x.inArcseconds());
    EXPECT_EQ(r.te_single->degrees_of_freedom, expected.degrees_of_freedom);
    ASSERT_EQ(r.te_positions.size(), 6u);
    const std::vector<int> lost{0, 0, 1, 1, 1, 0};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(r.te_positions[i].samples, static_cast<int>(series[i].size()));
        EXPECT_EQ(r.te_positions[i].lost, lost[i]) << "position " << i;
    }
}

// A recorded LSFE run: every figure and every measured vector as from the whole records.
TEST_F(CampaignBoundedRead, lsfeOfARecordedRunMatchesTheWholeRecords)
{
    hal::sim::SimConfig config;
    config.optics.distortion_k1 = 2e-3;
    hal::Bench bench = hal::sim::makeSimulatedBench(config);
    PlanParameters p;
    p.procedure = Procedure::Lsfe;
    p.lsfe.positions = 60;
    p.lsfe.captures = 4;
    p.lsfe.reference_every = 0;  // the grid alone: the drift's own tests are in campaign_robustness_test
    const Plan plan = buildPlan(p, planInstrumentOf(bench));
    auto session = create(plan, "lsfe.starbench");
    RunDevices devices{*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
    Runner runner(plan, devices, *session, RunOptions{});
    ASSERT_EQ(runner.run().state, RunState::Finished);
    session->close();

    const CampaignResult r = analyseSession(*session);
    ASSERT_TRUE(r.lsfe.has_value());

    const std::map<int, std::vector<CentroidSample>> whole = centroidsFromWholeRecords(*session);
    const std::map<int, TableAngles> readback = readbackFromWholeRecords(*session);
    std::vector<LsfeGridPosition> grid;
    for (const PlanStep &s : plan.steps)
        grid.push_back({readback.at(s.index), whole.at(s.index)});
    const PlanInstrument &inst = plan.instrument;
    const LsfeInstrument instrument{
        CameraModel::fromFieldOfView(Angle::degrees(inst.field_of_view_deg), inst.width_px, inst.height_px),
        pixelScaleOf(inst)};
    const LsfeResult expected = analyseLsfe(grid, instrument, AnalysisOptions{}.lsfe);
    EXPECT_EQ(r.lsfe->position_count, 60);
    EXPECT_EQ(r.lsfe->x.lsfe.inArcseconds(), expected.x.lsfe.inArcseconds());
    EXPECT_EQ(r.lsfe->y.lsfe.inArcseconds(), expected.y.lsfe.inArcseconds());
    EXPECT_EQ(r.lsfe->total.bias.inArcseconds(), expected.total.bias.inArcseconds());
    EXPECT_EQ(r.lsfe->delta_x.inArcseconds(), expected.delta_x.inArcseconds());
    EXPECT_EQ(r.lsfe->delta_y_arcsec, expected.delta_y_arcsec);
    ASSERT_EQ(r.lsfe->measured_vectors.size(), expected.measured_vectors.size());
    for (std::size_t i = 0; i < expected.measured_vectors.size(); ++i)
        EXPECT_EQ(r.lsfe->measured_vectors[i], expected.measured_vectors[i]) << "position " << i;
    EXPECT_GT(r.lsfe->x.lsfe.inArcseconds(), 0.0);
}

} // namespace
} // namespace starbench
