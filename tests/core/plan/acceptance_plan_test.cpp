#include "core/plan/plan.h"
#include "plan_test_support.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using plan_testing::parametersFor;

TEST(AcceptancePlan, HoldsTheFourPartsInOrderWithContiguousIndices)
{
    PlanParameters p = parametersFor(Procedure::Acceptance, 5);
    p.lsfe.positions = 600;
    const Plan plan = buildPlan(p, {});
    const std::vector<Procedure> order{Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe, Procedure::Lsfe};
    std::size_t next = 0;
    for (Procedure part : order) {
        PlanParameters alone = p;
        alone.procedure = part;
        const Plan expected = buildPlan(alone, {});
        SCOPED_TRACE(procedureName(part));
        ASSERT_LE(next + expected.steps.size(), plan.steps.size());
        for (const PlanStep &e : expected.steps) {
            const PlanStep &s = plan.steps[next];
            EXPECT_EQ(s.index, static_cast<int>(next));
            EXPECT_EQ(s.part, part);
            // Each part is the plan of that procedure alone.
            EXPECT_EQ(s.target.rotation_deg, e.target.rotation_deg);
            EXPECT_EQ(s.target.tilt_deg, e.target.tilt_deg);
            EXPECT_EQ(s.captures, e.captures);
            EXPECT_EQ(s.route_id, e.route_id);
            ++next;
        }
    }
    EXPECT_EQ(next, plan.steps.size());
    ASSERT_EQ(plan.ordering.size(), 2u);
    EXPECT_EQ(plan.ordering[0].part, Procedure::TeSingle);
    EXPECT_EQ(plan.ordering[1].part, Procedure::Lsfe);
}

} // namespace
} // namespace starbench
