#include "core/plan/move_time.h"
#include "core/plan/plan.h"
#include "core/plan/visit_order.h"
#include "plan_test_support.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <iostream>

namespace starbench {
namespace {

using plan_testing::parametersFor;
using plan_testing::pointsOnly;

TEST(MoveTime, TriangleBelowTheRampDistanceTrapezoidAbove)
{
    EXPECT_DOUBLE_EQ(axisMoveTimeS(1.25, 10.0, 20.0), 0.5);  // 2 sqrt(1.25 / 20)
    EXPECT_DOUBLE_EQ(axisMoveTimeS(5.0, 10.0, 20.0), 1.0);   // both formulas at v^2 / a
    EXPECT_DOUBLE_EQ(axisMoveTimeS(25.0, 10.0, 20.0), 3.0);  // 25 / 10 + 10 / 20
    EXPECT_DOUBLE_EQ(moveTimeS({0.0, 0.0}, {-1.0, 25.0}, 10.0, 20.0), 3.0);  // the longer axis
    EXPECT_DOUBLE_EQ(maxAxisDistanceDeg({1.0, 2.0}, {-2.0, 3.0}), 3.0);
    testing_support::expectInvalid([] { axisMoveTimeS(1.0, 0.0, 20.0); }, "max_speed_deg_s");
    testing_support::expectInvalid([] { axisMoveTimeS(1.0, 10.0, -1.0); }, "acceleration_deg_s2");
}

TEST(VisitOrder, VisitsPointsOnALineInTheirOrder)
{
    const std::vector<hal::TurntablePosition> points{{5, 0}, {2, 0}, {9, 0}, {1, 0}, {7, 0}, {3, 0},
                                                      {8, 0}, {4, 0}, {6, 0}, {10, 0}};
    const std::vector<int> order = shortTravelOrder(points, {0.0, 0.0}, 10.0, 20.0);
    ASSERT_EQ(order.size(), points.size());
    for (std::size_t i = 1; i < order.size(); ++i)
        EXPECT_LT(points[static_cast<std::size_t>(order[i - 1])].rotation_deg,
                  points[static_cast<std::size_t>(order[i])].rotation_deg);
    EXPECT_NEAR(pathCost(points, order, {0.0, 0.0}, 10.0, 20.0).travel_deg, 10.0, 1e-12);
    EXPECT_TRUE(shortTravelOrder({}, {}, 10.0, 20.0).empty());
    EXPECT_EQ(shortTravelOrder({{1, 1}}, {}, 10.0, 20.0), std::vector<int>{0});
}

std::vector<std::pair<double, double>> sortedPixels(const Plan &plan)
{
    std::vector<std::pair<double, double>> pixels;
    for (const auto &s : plan.steps)
        pixels.emplace_back(s.expected_x_px, s.expected_y_px);
    std::sort(pixels.begin(), pixels.end());
    return pixels;
}

std::vector<hal::TurntablePosition> targets(const Plan &plan)
{
    std::vector<hal::TurntablePosition> t;
    for (const auto &s : plan.steps)
        t.push_back(s.target);
    return t;
}

void expectShorterPermutation(Procedure procedure, double max_travel_ratio, double max_time_ratio)
{
    PlanParameters p = parametersFor(procedure);
    // The visit order's own figures are of the part's points, before the drift visits.
    const Plan ordered = pointsOnly(buildPlan(p, {}));
    p.optimise_order = false;
    const Plan generated = pointsOnly(buildPlan(p, {}));
    EXPECT_TRUE(generated.ordering.empty());
    EXPECT_EQ(sortedPixels(ordered), sortedPixels(generated));  // the same positions, reordered

    ASSERT_EQ(ordered.ordering.size(), 1u);
    const VisitOrderSummary &summary = ordered.ordering[0];
    std::vector<int> identity(ordered.steps.size());
    for (std::size_t i = 0; i < identity.size(); ++i)
        identity[i] = static_cast<int>(i);
    const PathCost before = pathCost(targets(generated), identity, {}, 10.0, 20.0);
    const PathCost after = pathCost(targets(ordered), identity, {}, 10.0, 20.0);
    EXPECT_DOUBLE_EQ(summary.generated_travel_deg, before.travel_deg);
    EXPECT_DOUBLE_EQ(summary.generated_move_time_s, before.move_time_s);
    EXPECT_DOUBLE_EQ(summary.ordered_travel_deg, after.travel_deg);
    EXPECT_DOUBLE_EQ(summary.ordered_move_time_s, after.move_time_s);
    const double travel_ratio = after.travel_deg / before.travel_deg;
    const double time_ratio = after.move_time_s / before.move_time_s;
    std::cout << procedureName(procedure) << ": travel " << before.travel_deg << " -> " << after.travel_deg
              << " deg (x" << travel_ratio << "), move time " << before.move_time_s << " -> " << after.move_time_s
              << " s (x" << time_ratio << ")\n";
    EXPECT_LT(travel_ratio, max_travel_ratio);
    EXPECT_LT(time_ratio, max_time_ratio);
}

TEST(VisitOrder, ShortensTheTravelOfTheDefaultLsfePlan)
{
    // Seen: travel x0.021 (42209 -> 893 deg), move time x0.133 (6676 -> 887 s).
    expectShorterPermutation(Procedure::Lsfe, 0.03, 0.15);
}

TEST(VisitOrder, ShortensTheTravelOfTheDefaultTeSinglePlan)
{
    // Seen: travel x0.159 (863 -> 137 deg), move time x0.363 (135 -> 49 s).
    expectShorterPermutation(Procedure::TeSingle, 0.2, 0.4);
}

} // namespace
} // namespace starbench
