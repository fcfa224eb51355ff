#include "core/plan/plan.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

TEST(ProcedureName, RoundTripsEveryProcedure)
{
    for (Procedure p : {Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe, Procedure::Lsfe,
                        Procedure::Acceptance}) {
        const auto back = procedureFromName(procedureName(p));
        ASSERT_TRUE(back.has_value()) << procedureName(p);
        EXPECT_EQ(*back, p);
    }
    EXPECT_EQ(procedureName(Procedure::TeSingle), "te-single");
    EXPECT_FALSE(procedureFromName("TE-SINGLE").has_value());
    EXPECT_FALSE(procedureFromName("").has_value());
}

} // namespace
} // namespace starbench
