#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"
#include "core/plan/plan.h"
#include "plan_test_support.h"

#include <gtest/gtest.h>
#include <cmath>

namespace starbench {
namespace {

using plan_testing::parametersFor;

bool mentions(const std::string &text, const std::string &needle)
{
    return text.find(needle) != std::string::npos;
}

TEST(DryRun, DefaultAcceptancePlanHasNoProblemsAndNoWarnings)
{
    const DryRunReport report = dryRun(buildPlan(parametersFor(Procedure::Acceptance), {}));
    EXPECT_TRUE(report.ok);
    EXPECT_TRUE(report.problems.empty()) << report.problems.front().message;
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
    ASSERT_EQ(report.parts.size(), 4u);
    double sum_s = 0.0;
    long long captures = 0;
    for (const auto &p : report.parts) {
        sum_s += p.duration_s;
        captures += p.captures;
    }
    EXPECT_NEAR(sum_s, report.estimated_duration_s, 1e-6);
    EXPECT_EQ(captures, report.captures);
    // 1800 s of series + 100 x 500 + (216 + 7 drift visits) x 10 + (5000 + 51 visits) x 20
    // captures of 100 ms, plus moves.
    EXPECT_EQ(report.captures, 9000 + 50000 + 2230 + 101020);
    EXPECT_GT(report.estimated_duration_s, 1800.0 + 15325.0 + 5404 * 0.3);
}

TEST(DryRun, FlagsTargetsBeyondTheLimitsNamingStepAxisValueAndLimit)
{
    PlanInstrument in;
    in.limits = {-5.0, 5.0, -5.0, 5.0};
    const Plan plan = buildPlan(parametersFor(Procedure::TeSingle), in);
    const DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    std::size_t offending = 0;
    int first = -1;
    for (const auto &s : plan.steps) {
        if (std::fabs(s.target.rotation_deg) > 5.0 || std::fabs(s.target.tilt_deg) > 5.0) {
            ++offending;
            if (first < 0)
                first = s.index;
        }
    }
    ASSERT_GT(offending, 10u);
    ASSERT_EQ(report.problems.size(), offending);
    const DryRunProblem &problem = report.problems.front();
    EXPECT_EQ(problem.step_index, first);
    EXPECT_TRUE(mentions(problem.message, "step " + std::to_string(first) + " (te-single)")) << problem.message;
    const PlanStep &s = plan.steps[static_cast<std::size_t>(first)];
    const bool rotation = std::fabs(s.target.rotation_deg) > 5.0;
    EXPECT_TRUE(mentions(problem.message, rotation ? "rotation" : "tilt")) << problem.message;
    EXPECT_TRUE(mentions(problem.message, "limit 5 deg") || mentions(problem.message, "limit -5 deg"))
        << problem.message;
    std::ostringstream value;
    value << (rotation ? s.target.rotation_deg : s.target.tilt_deg);
    EXPECT_TRUE(mentions(problem.message, value.str() + " deg")) << problem.message;
}

TEST(DryRun, FlagsASpotOffTheDetectorOrAwayFromItsTarget)
{
    Plan plan = buildPlan(parametersFor(Procedure::TeSingle), {});
    plan.steps[7].expected_x_px = -3.0;
    plan.steps[9].expected_y_px += 1.0;
    const DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    ASSERT_EQ(report.problems.size(), 2u);
    EXPECT_EQ(report.problems[0].step_index, 7);
    EXPECT_TRUE(mentions(report.problems[0].message, "off the 2048 x 2048 px detector")) << report.problems[0].message;
    EXPECT_EQ(report.problems[1].step_index, 9);
    EXPECT_TRUE(mentions(report.problems[1].message, "not at the expected")) << report.problems[1].message;
}

TEST(DryRun, WarnsOfParametersOutsideTheMethodWithoutRefusing)
{
    PlanParameters p = parametersFor(Procedure::Acceptance);
    p.te_static.duration_s = 600.0;
    p.te_single = {50, 100, 0.9};
    p.hsfe.step_pixel_fraction = 0.5;
    p.lsfe.positions = 300;
    p.lsfe.captures = 10;
    const DryRunReport report = dryRun(buildPlan(p, {}));
    EXPECT_TRUE(report.ok);
    ASSERT_EQ(report.warnings.size(), 6u);
    EXPECT_TRUE(mentions(report.warnings[0], "600 s")) << report.warnings[0];
    EXPECT_TRUE(mentions(report.warnings[1], "N = 50")) << report.warnings[1];
    EXPECT_TRUE(mentions(report.warnings[2], "K = 100")) << report.warnings[2];
    EXPECT_TRUE(mentions(report.warnings[3], "micro-step of 0.5")) << report.warnings[3];
    EXPECT_TRUE(mentions(report.warnings[4], "N = 300")) << report.warnings[4];
    EXPECT_TRUE(mentions(report.warnings[5], "M = 10")) << report.warnings[5];
}

PlanStep starAt(int index, Procedure part, double rotation_deg, double tilt_deg, int captures)
{
    const PlanInstrument in;
    const auto pixel = CameraModel::fromFieldOfView(Angle::degrees(in.field_of_view_deg), in.width_px, in.height_px)
                           .project(starDirectionInSensor({Angle::degrees(rotation_deg), Angle::degrees(tilt_deg)}));
    PlanStep s;
    s.index = index;
    s.part = part;
    s.kind = StepKind::StarCaptures;
    s.target = {rotation_deg, tilt_deg};
    s.expected_x_px = pixel->x();
    s.expected_y_px = pixel->y();
    s.captures = captures;
    return s;
}

TEST(DryRun, DurationMatchesAHandCalculation)
{
    Plan plan;
    plan.parameters = parametersFor(Procedure::Acceptance);
    PlanStep series;
    series.index = 0;
    series.part = Procedure::TeStatic;
    series.kind = StepKind::AttitudeSeries;
    series.captures = 300;
    plan.steps = {series, starAt(1, Procedure::TeSingle, 1.0, 0.0, 10), starAt(2, Procedure::TeSingle, 1.0, 3.0, 5),
                  starAt(3, Procedure::Lsfe, -7.0, -1.0, 20)};
    // 10 deg/s, 20 deg/s^2: moves up to v^2/a = 5 deg are triangles, 2 sqrt(d / a).
    const double series_s = 0.3 + 300 / 5.0;
    const double first_s = 2.0 * std::sqrt(1.0 / 20.0) + 0.3 + 10 * 0.1;
    const double second_s = 2.0 * std::sqrt(3.0 / 20.0) + 0.3 + 5 * 0.1;
    const double third_s = (8.0 / 10.0 + 10.0 / 20.0) + 0.3 + 20 * 0.1;  // 8 deg: trapezoid
    const DryRunReport report = dryRun(plan);
    EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front().message);
    EXPECT_NEAR(report.estimated_duration_s, series_s + first_s + second_s + third_s, 1e-9);
    EXPECT_NEAR(report.travel_deg, 0.0 + 1.0 + 3.0 + 8.0, 1e-12);
    EXPECT_EQ(report.captures, 335);
    ASSERT_EQ(report.parts.size(), 3u);
    EXPECT_EQ(report.parts[0].part, Procedure::TeStatic);
    EXPECT_NEAR(report.parts[0].duration_s, series_s, 1e-9);
    EXPECT_EQ(report.parts[1].steps, 2);
    EXPECT_EQ(report.parts[1].captures, 15);
    EXPECT_NEAR(report.parts[1].duration_s, first_s + second_s, 1e-9);
    EXPECT_NEAR(report.parts[2].duration_s, third_s, 1e-9);
}

TEST(DryRun, SaysWhatEachPartIsMeasuredFromAndRefusesStarStepsWithoutCentroids)
{
    Plan plan;
    plan.parameters = parametersFor(Procedure::Acceptance);
    PlanStep series;
    series.index = 0;
    series.part = Procedure::TeStatic;
    series.kind = StepKind::AttitudeSeries;
    series.captures = 300;
    plan.steps = {series, starAt(1, Procedure::TeSingle, 1.0, 0.0, 10)};
    const DryRunReport pixels = dryRun(plan);
    ASSERT_EQ(pixels.parts.size(), 2u);
    EXPECT_EQ(pixels.parts[0].source, "attitude stream");
    EXPECT_EQ(pixels.parts[1].source, "centroids from the sensor's pixels");
    EXPECT_TRUE(mentions(dryRunToJson(pixels), "\"source\": \"centroids from the sensor's pixels\"")) << dryRunToJson(pixels);

    // Reported centroids come one per output of the stream (5 Hz), not one per exposure.
    plan.instrument.centroids = CentroidSource::Reported;
    const DryRunReport reported = dryRun(plan);
    EXPECT_TRUE(reported.ok);
    EXPECT_EQ(reported.parts[1].source, "centroids the sensor reports");
    EXPECT_NEAR(reported.parts[1].duration_s - pixels.parts[1].duration_s, 10 * (0.2 - 0.1), 1e-9);

    plan.instrument.centroids = CentroidSource::None;
    const DryRunReport none = dryRun(plan);
    EXPECT_FALSE(none.ok);
    ASSERT_EQ(none.problems.size(), 1u);
    EXPECT_EQ(none.problems[0].step_index, 1);
    EXPECT_TRUE(mentions(none.problems[0].message, "step 1 (te-single): a star step needs centroids, and the star sensor "
                                                   "sends no pixels and reports no star centroids"))
        << none.problems[0].message;
    EXPECT_EQ(centroidSourceName(CentroidSource::Reported), "reported");
}

TEST(DryRun, ReportsAnUnusableInstrumentInsteadOfThrowing)
{
    Plan plan = buildPlan(parametersFor(Procedure::TeSingle), {});
    plan.instrument.max_speed_deg_s = 0.0;
    const DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].step_index, -1);
    EXPECT_TRUE(mentions(report.problems[0].message, "instrument.max_speed_deg_s")) << report.problems[0].message;

    Plan out_of_order = buildPlan(parametersFor(Procedure::TeSingle), {});
    out_of_order.steps[4].index = 40;
    const DryRunReport second = dryRun(out_of_order);
    ASSERT_EQ(second.problems.size(), 1u);
    EXPECT_EQ(second.problems[0].step_index, 4);
}

TEST(DryRun, JsonCarriesTheVerdictAndTheEstimates)
{
    const std::string json = dryRunToJson(dryRun(buildPlan(parametersFor(Procedure::TeStatic), {})));
    EXPECT_TRUE(mentions(json, "\"schema\": \"starbench.dry-run\"")) << json;
    EXPECT_TRUE(mentions(json, "\"ok\": true")) << json;
    EXPECT_TRUE(mentions(json, "\"captures\": 9000")) << json;
    const std::size_t at = json.find("\"estimated_duration_s\": ");
    ASSERT_NE(at, std::string::npos) << json;
    EXPECT_NEAR(std::stod(json.substr(at + 24)), 1800.0 + 30 * 0.3, 1e-6) << json;  // no moves
}

} // namespace
} // namespace starbench
