#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"
#include "core/plan/plan.h"
#include "core/plan/sampling.h"
#include "plan_test_support.h"

#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <set>

namespace starbench {
namespace {

using plan_testing::parametersFor;
using plan_testing::pointsOnly;

std::map<int, std::vector<PlanStep>> routesOf(const Plan &plan)
{
    std::map<int, std::vector<PlanStep>> routes;
    for (const auto &s : plan.steps)
        routes[s.route_id].push_back(s);
    return routes;
}

TEST(HsfePlan, SixRoutesThreePerAxisInRouteOrder)
{
    const Plan plan = pointsOnly(buildPlan(parametersFor(Procedure::Hsfe), {}));
    ASSERT_EQ(plan.steps.size(), 6u * 36u);
    const auto routes = routesOf(plan);
    ASSERT_EQ(routes.size(), 6u);
    int previous_route = 0;
    for (const auto &s : plan.steps) {
        EXPECT_GE(s.route_id, previous_route);  // routes are walked one after the other
        previous_route = s.route_id;
        EXPECT_EQ(s.captures, 10);
        EXPECT_EQ(s.part, Procedure::Hsfe);
    }
    const double step_px = 1.0 / 3.5;
    for (const auto &[id, steps] : routes) {
        ASSERT_GE(id, 1);
        ASSERT_LE(id, 6);
        ASSERT_EQ(steps.size(), 36u);
        const bool along_x = id <= 3;  // routes 1-3 move along detector X, 4-6 along Y
        for (std::size_t i = 0; i < steps.size(); ++i) {
            EXPECT_EQ(steps[i].route_step, static_cast<int>(i));
            if (i == 0)
                continue;
            const double dx = steps[i].expected_x_px - steps[i - 1].expected_x_px;
            const double dy = steps[i].expected_y_px - steps[i - 1].expected_y_px;
            EXPECT_NEAR(along_x ? dx : dy, step_px, 1e-9) << "route " << id;
            EXPECT_EQ(along_x ? dy : dx, 0.0) << "route " << id;
        }
    }
}

TEST(HsfePlan, MicroStepIsAboutTenArcsecondsOfTableAngle)
{
    const Plan plan = pointsOnly(buildPlan(parametersFor(Procedure::Hsfe), {}));
    const double expected_arcsec = 20.0 * 3600.0 / 2048.0 / 3.5;  // 10.04"
    for (const auto &[id, steps] : routesOf(plan)) {
        for (std::size_t i = 1; i < steps.size(); ++i) {
            const double moved_deg = id <= 3 ? steps[i].target.rotation_deg - steps[i - 1].target.rotation_deg
                                             : steps[i].target.tilt_deg - steps[i - 1].target.tilt_deg;
            // The pinhole's angle per pixel is within 2.5 % of the IFOV over the region.
            EXPECT_NEAR(moved_deg * 3600.0, expected_arcsec, 0.025 * expected_arcsec) << "route " << id;
        }
    }
}

TEST(HsfePlan, TargetsPutTheSpotOnTheExpectedPixel)
{
    const PlanInstrument in;
    const Plan plan = pointsOnly(buildPlan(parametersFor(Procedure::Hsfe), in));
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(in.field_of_view_deg), in.width_px,
                                                            in.height_px);
    for (const auto &s : plan.steps) {
        const auto pixel = camera.project(
            starDirectionInSensor({Angle::degrees(s.target.rotation_deg), Angle::degrees(s.target.tilt_deg)}));
        ASSERT_TRUE(pixel.has_value());
        EXPECT_NEAR(pixel->x(), s.expected_x_px, 1e-6);
        EXPECT_NEAR(pixel->y(), s.expected_y_px, 1e-6);
    }
}

TEST(HsfePlan, RoutesSpreadOverTheRegionWithDifferentSubPixelPhases)
{
    const Plan plan = pointsOnly(buildPlan(parametersFor(Procedure::Hsfe), {}));
    const PixelBox region = centralRegion(2048, 2048, 0.8);
    // For each axis: which third of the region (column, row) each route's middle sits in.
    std::set<int> columns[2], rows[2];
    std::set<long> across_phases[2];
    std::set<std::pair<int, int>> cells;
    for (const auto &[id, steps] : routesOf(plan)) {
        const int axis = id <= 3 ? 0 : 1;
        for (const auto &s : steps)
            EXPECT_TRUE(region.contains({s.expected_x_px, s.expected_y_px})) << "route " << id;
        const PlanStep &middle = steps[steps.size() / 2];
        const int column = static_cast<int>((middle.expected_x_px - region.min_x_px) / region.widthPx() * 3);
        const int row = static_cast<int>((middle.expected_y_px - region.min_y_px) / region.heightPx() * 3);
        columns[axis].insert(column);
        rows[axis].insert(row);
        cells.insert({column, row});
        const double across = axis == 0 ? middle.expected_y_px : middle.expected_x_px;
        across_phases[axis].insert(std::lround((across - std::floor(across)) * 1000.0));
    }
    for (int axis = 0; axis < 2; ++axis) {
        EXPECT_EQ(columns[axis], (std::set<int>{0, 1, 2})) << "axis " << axis;
        EXPECT_EQ(rows[axis], (std::set<int>{0, 1, 2})) << "axis " << axis;
        EXPECT_EQ(across_phases[axis].size(), 3u) << "axis " << axis;
    }
    EXPECT_EQ(cells.size(), 6u);  // no two routes share a cell
}

TEST(HsfePlan, RouteLengthAndCapturesAreOptions)
{
    PlanParameters p = parametersFor(Procedure::Hsfe);
    p.hsfe.steps_per_route = 12;
    p.hsfe.captures_per_step = 4;
    p.hsfe.step_pixel_fraction = 0.25;
    const Plan plan = pointsOnly(buildPlan(p, {}));
    ASSERT_EQ(plan.steps.size(), 72u);
    EXPECT_EQ(plan.steps[5].captures, 4);
    EXPECT_NEAR(plan.steps[11].expected_x_px - plan.steps[0].expected_x_px, 11 * 0.25, 1e-9);
    EXPECT_TRUE(plan.ordering.empty());  // routes are never reordered
}

} // namespace
} // namespace starbench
