#include "core/plan/plan.h"
#include "core/plan/sampling.h"
#include "plan_test_support.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

using plan_testing::parametersFor;
using plan_testing::pointsOnly;

TEST(LsfePlan, NPositionsInsideTheRegionWithMCaptures)
{
    const Plan plan = pointsOnly(buildPlan(parametersFor(Procedure::Lsfe), {}));
    ASSERT_EQ(plan.steps.size(), 5000u);
    const PixelBox region = centralRegion(2048, 2048, 0.9);
    double min_x = 1e9, max_x = -1e9;
    for (const auto &s : plan.steps) {
        EXPECT_TRUE(region.contains({s.expected_x_px, s.expected_y_px}));
        EXPECT_EQ(s.captures, 20);
        EXPECT_EQ(s.part, Procedure::Lsfe);
        min_x = std::min(min_x, s.expected_x_px);
        max_x = std::max(max_x, s.expected_x_px);
    }
    EXPECT_LT(min_x - region.min_x_px, 5.0);  // the region is used to its edges
    EXPECT_LT(region.max_x_px - max_x, 5.0);
}

// How many points fall in each cell of the jittered grid over `region`.
std::vector<int> cellCounts(const Plan &plan, const PixelBox &region, int count)
{
    const std::vector<int> columns = jitteredGridColumnsPerRow(count, region.widthPx(), region.heightPx());
    std::vector<int> offsets{0};
    for (int c : columns)
        offsets.push_back(offsets.back() + c);
    std::vector<int> counts(static_cast<std::size_t>(count), 0);
    const double row_h = region.heightPx() / static_cast<double>(columns.size());
    for (const auto &s : plan.steps) {
        const int row = std::clamp(static_cast<int>((s.expected_y_px - region.min_y_px) / row_h), 0,
                                   static_cast<int>(columns.size()) - 1);
        const int n = columns[static_cast<std::size_t>(row)];
        const int column = std::clamp(static_cast<int>((s.expected_x_px - region.min_x_px) / region.widthPx() * n), 0, n - 1);
        ++counts[static_cast<std::size_t>(offsets[static_cast<std::size_t>(row)] + column)];
    }
    return counts;
}

TEST(LsfePlan, JitteredGridPutsOnePointInEveryCell)
{
    PlanParameters p = parametersFor(Procedure::Lsfe);
    p.lsfe.jittered_grid = true;
    const PixelBox region = centralRegion(2048, 2048, 0.9);
    const std::vector<int> jittered = cellCounts(pointsOnly(buildPlan(p, {})), region, 5000);
    EXPECT_EQ(std::count(jittered.begin(), jittered.end(), 1), 5000);

    // Plain uniform sampling leaves about 1/e of the cells empty.
    const std::vector<int> uniform = cellCounts(pointsOnly(buildPlan(parametersFor(Procedure::Lsfe), {})), region, 5000);
    EXPECT_GT(std::count(uniform.begin(), uniform.end(), 0), 1500);
}

TEST(LsfePlan, JitteredGridIsNearSquare)
{
    const std::vector<int> columns = jitteredGridColumnsPerRow(5000, 1843.2, 1843.2);
    ASSERT_EQ(columns.size(), 71u);
    int total = 0;
    for (int c : columns) {
        EXPECT_TRUE(c == 70 || c == 71) << c;
        total += c;
    }
    EXPECT_EQ(total, 5000);
    // A wide region gets more columns than rows.
    const std::vector<int> wide = jitteredGridColumnsPerRow(200, 400.0, 100.0);
    EXPECT_EQ(wide.size(), 7u);
    EXPECT_EQ(wide.front(), 29);
}

} // namespace
} // namespace starbench
