#include "core/plan/plan.h"
#include "core/plan/sampling.h"
#include "plan_test_support.h"
#include "support/expect_field_error.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

using plan_testing::expectPlansEqual;
using plan_testing::parametersFor;
using plan_testing::pointsOnly;
using testing_support::expectFieldError;
using testing_support::expectInvalid;

TEST(BuildPlan, SameParametersGiveTheSamePlan)
{
    PlanParameters p = parametersFor(Procedure::Acceptance, 42);
    p.lsfe.positions = 800;
    expectPlansEqual(buildPlan(p, {}), buildPlan(p, {}));
}

TEST(BuildPlan, PinnedPositionsForSeedOne)
{
    // The generator draws 53-bit doubles itself, so these hold on every platform: a change
    // of the seed derivation, the region or the draw order moves them.
    PlanParameters p = parametersFor(Procedure::TeSingle, 1);
    p.optimise_order = false;
    const Plan plan = buildPlan(p, {});
    EXPECT_EQ(plan.steps[0].expected_x_px, 1647.9471073922059);
    EXPECT_EQ(plan.steps[0].expected_y_px, 1338.8562102080514);
    EXPECT_EQ(plan.steps[1].expected_x_px, 1231.7891214588121);
    EXPECT_EQ(plan.steps[1].expected_y_px, 532.53432223749235);

    std::mt19937_64 raw(7);
    const double unit = uniformUnit(raw);
    EXPECT_EQ(unit, 0.75438530415285798);
    EXPECT_DOUBLE_EQ(unit, static_cast<double>(std::mt19937_64(7)() >> 11) / 9007199254740992.0);
}

TEST(BuildPlan, DifferentSeedsGiveDifferentPositions)
{
    const Plan a = pointsOnly(buildPlan(parametersFor(Procedure::Lsfe, 1), {}));
    const Plan b = pointsOnly(buildPlan(parametersFor(Procedure::Lsfe, 2), {}));
    ASSERT_EQ(a.steps.size(), b.steps.size());
    int same = 0;
    for (std::size_t i = 0; i < a.steps.size(); ++i)
        same += a.steps[i].expected_x_px == b.steps[i].expected_x_px;
    EXPECT_EQ(same, 0);
}

TEST(BuildPlan, PartsOfAPlanDrawUnrelatedPositions)
{
    // te-single and lsfe share the seed and (by default) nearly the same region: their
    // first positions must still differ.
    PlanParameters te = parametersFor(Procedure::TeSingle, 3);
    PlanParameters lsfe = parametersFor(Procedure::Lsfe, 3);
    te.optimise_order = lsfe.optimise_order = false;
    lsfe.lsfe.region_fraction = te.te_single.field_fraction;
    EXPECT_NE(buildPlan(te, {}).steps[0].expected_x_px, buildPlan(lsfe, {}).steps[0].expected_x_px);
}

TEST(BuildPlan, TeStaticChunksTheSeriesWithAShorterLastChunk)
{
    PlanParameters p = parametersFor(Procedure::TeStatic);
    p.te_static = {130.0, 5.0, 60.0};
    const Plan plan = buildPlan(p, {});
    ASSERT_EQ(plan.steps.size(), 3u);
    EXPECT_EQ(plan.steps[0].captures, 300);
    EXPECT_EQ(plan.steps[1].captures, 300);
    EXPECT_EQ(plan.steps[2].captures, 50);
    for (const auto &s : plan.steps) {
        EXPECT_EQ(s.kind, StepKind::AttitudeSeries);
        EXPECT_EQ(s.part, Procedure::TeStatic);
        EXPECT_EQ(s.target.rotation_deg, 0.0);
        EXPECT_EQ(s.target.tilt_deg, 0.0);
    }
    EXPECT_TRUE(plan.ordering.empty());
    EXPECT_EQ(buildPlan(parametersFor(Procedure::TeStatic), {}).steps.size(), 30u);  // 1800 s / 60 s
    p.te_static = {30.0, 5.0, 600.0};  // a chunk longer than the series: one step
    const Plan one = buildPlan(p, {});
    ASSERT_EQ(one.steps.size(), 1u);
    EXPECT_EQ(one.steps[0].captures, 150);
}

TEST(BuildPlan, TeSinglePositionsLieInTheFieldFractionWithTheirCaptures)
{
    const PlanInstrument in;
    const Plan plan = buildPlan(parametersFor(Procedure::TeSingle), in);
    ASSERT_EQ(plan.steps.size(), 100u);
    const double centre = 0.5 * (in.width_px - 1), half = 0.45 * in.width_px;
    for (const auto &s : plan.steps) {
        EXPECT_EQ(s.kind, StepKind::StarCaptures);
        EXPECT_EQ(s.captures, 500);
        EXPECT_EQ(s.route_id, 0);
        EXPECT_EQ(s.route_step, -1);
        EXPECT_LE(std::fabs(s.expected_x_px - centre), half);
        EXPECT_LE(std::fabs(s.expected_y_px - centre), half);
    }
}

// Pearson's chi-square of the counts in a cells x cells grid over the region.
double chiSquare(const Plan &plan, double fraction, int cells)
{
    const PixelBox box = centralRegion(plan.instrument.width_px, plan.instrument.height_px, fraction);
    std::vector<int> counts(static_cast<std::size_t>(cells * cells), 0);
    for (const auto &s : plan.steps) {
        // Positions outside the box count in its border cells.
        const int cx = std::clamp(static_cast<int>(std::floor((s.expected_x_px - box.min_x_px) / box.widthPx() * cells)), 0, cells - 1);
        const int cy = std::clamp(static_cast<int>(std::floor((s.expected_y_px - box.min_y_px) / box.heightPx() * cells)), 0, cells - 1);
        ++counts[static_cast<std::size_t>(cy * cells + cx)];
    }
    const double expected = static_cast<double>(plan.steps.size()) / (cells * cells);
    double chi2 = 0.0;
    for (int c : counts)
        chi2 += (c - expected) * (c - expected) / expected;
    return chi2;
}

TEST(BuildPlan, TeSinglePositionsAreUniformOverTheField)
{
    // Quadrants of the default plan (3 dof: 16.3 is p = 0.001), and a 4 x 4 grid over
    // 1600 positions for several seeds (15 dof: 37.7 is p = 0.001), which a generator
    // that clusters towards the centre or an edge fails.
    EXPECT_LT(chiSquare(buildPlan(parametersFor(Procedure::TeSingle), {}), 0.9, 2), 16.3);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        PlanParameters p = parametersFor(Procedure::TeSingle, seed);
        p.te_single.positions = 1600;
        const Plan plan = buildPlan(p, {});
        EXPECT_LT(chiSquare(plan, 0.9, 4), 37.7) << "seed " << seed;
        // ... and the whole region is used, not a smaller one.
        EXPECT_GT(chiSquare(plan, 0.6, 4), 37.7) << "seed " << seed;
    }
}

TEST(BuildPlan, RefusesParametersOutOfRangeNamingThem)
{
    const auto with = [](auto change, Procedure procedure = Procedure::Acceptance) {
        PlanParameters p = parametersFor(procedure);
        change(p);
        return [p] { buildPlan(p, {}); };
    };
    expectInvalid(with([](PlanParameters &p) { p.te_single.positions = 0; }),
                  "plan: parameters.te_single.positions: expected a whole number in 1 .. 1000000, got 0");
    expectInvalid(with([](PlanParameters &p) { p.te_single.captures = -1; }), "te_single.captures");
    // One capture has no spread: the analysis could not compute a TE from it.
    expectInvalid(with([](PlanParameters &p) { p.te_single.captures = 1; }), "plan: parameters.te_single.captures: expected at least 2 (temporal error is the spread of a position's centroids), got 1");
    expectInvalid(with([](PlanParameters &p) { p.te_single.field_fraction = 1.2; }),
                  "plan: parameters.te_single.field_fraction: expected a number in 0 .. 1 (0 excluded), got 1.2");
    expectInvalid(with([](PlanParameters &p) { p.te_single.field_fraction = 0.0; }), "te_single.field_fraction");
    expectInvalid(with([](PlanParameters &p) { p.te_static.duration_s = 0.0; }), "te_static.duration_s");
    expectInvalid(with([](PlanParameters &p) { p.te_static.rate_hz = -5.0; }),
                  "plan: parameters.te_static.rate_hz: expected a number above 0, got -5");
    expectInvalid(with([](PlanParameters &p) { p.te_static.chunk_s = std::nan(""); }), "te_static.chunk_s");
    expectInvalid(with([](PlanParameters &p) { p.hsfe.step_pixel_fraction = 1.0; }),
                  "plan: parameters.hsfe.step_pixel_fraction: expected a number in 0 .. 1 (0 and 1 excluded), got 1");
    expectInvalid(with([](PlanParameters &p) { p.hsfe.steps_per_route = 0; }), "hsfe.steps_per_route");
    expectInvalid(with([](PlanParameters &p) { p.hsfe.steps_per_route = 5000; }), "hsfe.steps_per_route");
    expectInvalid(with([](PlanParameters &p) { p.hsfe.captures_per_step = 0; }), "hsfe.captures_per_step");
    expectInvalid(with([](PlanParameters &p) { p.hsfe.region_fraction = -0.1; }), "hsfe.region_fraction");
    expectInvalid(with([](PlanParameters &p) { p.lsfe.positions = 0; }), "lsfe.positions");
    expectInvalid(with([](PlanParameters &p) { p.lsfe.captures = 0; }), "lsfe.captures");
    expectInvalid(with([](PlanParameters &p) { p.lsfe.captures = 1; }), "plan: parameters.lsfe.captures: expected at least 2 (the LSFE removes each position's temporal noise), got 1");
    expectInvalid(with([](PlanParameters &p) { p.lsfe.region_fraction = 2.0; }), "lsfe.region_fraction");
    expectInvalid(with([](PlanParameters &p) { p.procedure = static_cast<Procedure>(9); }), "procedure");

    // A part's parameters matter only to a plan that has that part.
    PlanParameters te = parametersFor(Procedure::TeSingle);
    te.lsfe.positions = 0;
    EXPECT_NO_THROW(buildPlan(te, {}));
}

TEST(BuildPlan, RefusesAnInstrumentOutOfRangeNamingTheField)
{
    const auto with = [](auto change) {
        PlanInstrument in;
        change(in);
        return [in] { buildPlan(parametersFor(Procedure::TeSingle), in); };
    };
    expectInvalid(with([](PlanInstrument &i) { i.width_px = 0; }),
                  "plan: instrument.width_px: expected a whole number in 1 .. 1000000, got 0");
    expectInvalid(with([](PlanInstrument &i) { i.height_px = -4; }), "instrument.height_px");
    expectInvalid(with([](PlanInstrument &i) { i.field_of_view_deg = 0.0; }),
                  "plan: instrument.field_of_view_deg: expected a number in 0 .. 180 deg (0 and 180 excluded), got 0");
    expectInvalid(with([](PlanInstrument &i) { i.max_speed_deg_s = 0.0; }), "instrument.max_speed_deg_s");
    expectInvalid(with([](PlanInstrument &i) { i.acceleration_deg_s2 = -1.0; }), "instrument.acceleration_deg_s2");
    expectInvalid(with([](PlanInstrument &i) { i.attitude_rate_hz = 0.0; }), "instrument.attitude_rate_hz");
    expectInvalid(with([](PlanInstrument &i) { i.settle_s = -0.1; }),
                  "plan: instrument.settle_s: expected a number at least 0 s, got -0.1");
    expectInvalid(with([](PlanInstrument &i) { i.limits.rotation_max_deg = -40.0; }),
                  "plan: instrument.limits.rotation_max_deg: expected a number above rotation_min_deg");
}

TEST(BuildPlan, ARefusalIsAFieldErrorOfTheOneShape)
{
    PlanParameters p = parametersFor(Procedure::Lsfe);
    p.lsfe.region_fraction = 2.0;
    expectFieldError([&] { validatePlanParameters(p, {}, "night.plan.json"); },
                     {"night.plan.json", "parameters.lsfe.region_fraction", "a number in 0 .. 1 (0 excluded)", "2"});
    PlanInstrument in;
    in.exposure_ms = -1.0;
    // Built from parameters, with no file: the label "plan".
    expectFieldError([&] { validatePlanInstrument(in); },
                     {"plan", "instrument.exposure_ms", "a number at least 0 ms", "-1"});
}

TEST(PartsOf, AcceptanceRunsTheFourPartsInTheMethodsOrder)
{
    EXPECT_EQ(partsOf(Procedure::Acceptance),
              (std::vector<Procedure>{Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe, Procedure::Lsfe}));
    EXPECT_EQ(partsOf(Procedure::Hsfe), std::vector<Procedure>{Procedure::Hsfe});
    EXPECT_EQ(stepKindFromName(stepKindName(StepKind::AttitudeSeries)), StepKind::AttitudeSeries);
    EXPECT_EQ(stepKindFromName(stepKindName(StepKind::StarCaptures)), StepKind::StarCaptures);
    EXPECT_FALSE(stepKindFromName("capture").has_value());
}

} // namespace
} // namespace starbench
