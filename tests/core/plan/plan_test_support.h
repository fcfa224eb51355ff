#pragma once

#include "core/plan/plan.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace starbench::plan_testing {

// Every field of two plans equal, exactly (the JSON keeps doubles to the last bit).
inline void expectPlansEqual(const Plan &a, const Plan &b)
{
    const PlanParameters &p = a.parameters, &q = b.parameters;
    EXPECT_EQ(p.procedure, q.procedure);
    EXPECT_EQ(p.seed, q.seed);
    EXPECT_EQ(p.optimise_order, q.optimise_order);
    EXPECT_EQ(p.te_static.duration_s, q.te_static.duration_s);
    EXPECT_EQ(p.te_static.rate_hz, q.te_static.rate_hz);
    EXPECT_EQ(p.te_static.chunk_s, q.te_static.chunk_s);
    EXPECT_EQ(p.te_single.positions, q.te_single.positions);
    EXPECT_EQ(p.te_single.captures, q.te_single.captures);
    EXPECT_EQ(p.te_single.field_fraction, q.te_single.field_fraction);
    EXPECT_EQ(p.hsfe.step_pixel_fraction, q.hsfe.step_pixel_fraction);
    EXPECT_EQ(p.hsfe.steps_per_route, q.hsfe.steps_per_route);
    EXPECT_EQ(p.hsfe.captures_per_step, q.hsfe.captures_per_step);
    EXPECT_EQ(p.hsfe.region_fraction, q.hsfe.region_fraction);
    EXPECT_EQ(p.hsfe.reference_every, q.hsfe.reference_every);
    EXPECT_EQ(p.lsfe.positions, q.lsfe.positions);
    EXPECT_EQ(p.lsfe.captures, q.lsfe.captures);
    EXPECT_EQ(p.lsfe.region_fraction, q.lsfe.region_fraction);
    EXPECT_EQ(p.lsfe.jittered_grid, q.lsfe.jittered_grid);
    EXPECT_EQ(p.lsfe.reference_every, q.lsfe.reference_every);
    EXPECT_EQ(p.sensitivity.magnitude_min, q.sensitivity.magnitude_min);
    EXPECT_EQ(p.sensitivity.magnitude_max, q.sensitivity.magnitude_max);
    EXPECT_EQ(p.sensitivity.magnitude_step, q.sensitivity.magnitude_step);
    EXPECT_EQ(p.sensitivity.positions, q.sensitivity.positions);
    EXPECT_EQ(p.sensitivity.off_axis_fraction, q.sensitivity.off_axis_fraction);
    EXPECT_EQ(p.sensitivity.captures, q.sensitivity.captures);
    EXPECT_EQ(p.rate.rates_deg_s, q.rate.rates_deg_s);
    EXPECT_EQ(p.rate.axes, q.rate.axes);
    EXPECT_EQ(p.rate.samples, q.rate.samples);
    EXPECT_EQ(p.rate.field_fraction, q.rate.field_fraction);
    EXPECT_EQ(p.thermal.setpoints_c, q.thermal.setpoints_c);
    EXPECT_EQ(p.thermal.settle_rate_c_per_min, q.thermal.settle_rate_c_per_min);
    EXPECT_EQ(p.thermal.settle_hold_s, q.thermal.settle_hold_s);
    EXPECT_EQ(p.thermal.settle_interval_s, q.thermal.settle_interval_s);
    EXPECT_EQ(p.thermal.settle_timeout_s, q.thermal.settle_timeout_s);
    EXPECT_EQ(p.thermal.positions, q.thermal.positions);
    EXPECT_EQ(p.thermal.off_axis_fraction, q.thermal.off_axis_fraction);
    EXPECT_EQ(p.thermal.captures, q.thermal.captures);

    const PlanInstrument &i = a.instrument, &j = b.instrument;
    EXPECT_EQ(i.width_px, j.width_px);
    EXPECT_EQ(i.height_px, j.height_px);
    EXPECT_EQ(i.field_of_view_deg, j.field_of_view_deg);
    EXPECT_EQ(i.limits.rotation_min_deg, j.limits.rotation_min_deg);
    EXPECT_EQ(i.limits.rotation_max_deg, j.limits.rotation_max_deg);
    EXPECT_EQ(i.limits.tilt_min_deg, j.limits.tilt_min_deg);
    EXPECT_EQ(i.limits.tilt_max_deg, j.limits.tilt_max_deg);
    EXPECT_EQ(i.max_speed_deg_s, j.max_speed_deg_s);
    EXPECT_EQ(i.acceleration_deg_s2, j.acceleration_deg_s2);
    EXPECT_EQ(i.settle_s, j.settle_s);
    EXPECT_EQ(i.exposure_ms, j.exposure_ms);
    EXPECT_EQ(i.attitude_rate_hz, j.attitude_rate_hz);

    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
        const PlanStep &s = a.steps[k], &t = b.steps[k];
        SCOPED_TRACE("step " + std::to_string(k));
        EXPECT_EQ(s.index, t.index);
        EXPECT_EQ(s.part, t.part);
        EXPECT_EQ(s.kind, t.kind);
        EXPECT_EQ(s.target.rotation_deg, t.target.rotation_deg);
        EXPECT_EQ(s.target.tilt_deg, t.target.tilt_deg);
        EXPECT_EQ(s.expected_x_px, t.expected_x_px);
        EXPECT_EQ(s.expected_y_px, t.expected_y_px);
        EXPECT_EQ(s.captures, t.captures);
        EXPECT_EQ(s.route_id, t.route_id);
        EXPECT_EQ(s.route_step, t.route_step);
        EXPECT_EQ(s.drift_reference, t.drift_reference);
        EXPECT_EQ(s.hasStarMagnitude(), t.hasStarMagnitude());
        if (s.hasStarMagnitude()) {
            EXPECT_EQ(s.star_magnitude, t.star_magnitude);
        }
        EXPECT_EQ(s.hasRate(), t.hasRate());
        if (s.hasRate()) {
            EXPECT_EQ(s.rate_deg_s, t.rate_deg_s);
            EXPECT_EQ(s.rate_axis, t.rate_axis);
            EXPECT_EQ(s.sweep_end.rotation_deg, t.sweep_end.rotation_deg);
            EXPECT_EQ(s.sweep_end.tilt_deg, t.sweep_end.tilt_deg);
        }
        EXPECT_EQ(s.hasChamberSetpoint(), t.hasChamberSetpoint());
        if (s.hasChamberSetpoint()) {
            EXPECT_EQ(s.chamber_setpoint_c, t.chamber_setpoint_c);
        }
        EXPECT_EQ(s.plateau, t.plateau);
        if (::testing::Test::HasFailure())
            return;  // one step's report is enough
    }
    ASSERT_EQ(a.ordering.size(), b.ordering.size());
    for (std::size_t k = 0; k < a.ordering.size(); ++k) {
        EXPECT_EQ(a.ordering[k].part, b.ordering[k].part);
        EXPECT_EQ(a.ordering[k].generated_travel_deg, b.ordering[k].generated_travel_deg);
        EXPECT_EQ(a.ordering[k].ordered_travel_deg, b.ordering[k].ordered_travel_deg);
        EXPECT_EQ(a.ordering[k].generated_move_time_s, b.ordering[k].generated_move_time_s);
        EXPECT_EQ(a.ordering[k].ordered_move_time_s, b.ordering[k].ordered_move_time_s);
    }
}

// The plan's points: its steps without the drift reference visits (docs/PLANS.md), for
// the tests of a part's layout and order.
inline Plan pointsOnly(Plan plan)
{
    std::erase_if(plan.steps, [](const PlanStep &s) { return s.drift_reference; });
    return plan;
}

inline PlanParameters parametersFor(Procedure procedure, std::uint64_t seed = 1)
{
    PlanParameters p;
    p.procedure = procedure;
    p.seed = seed;
    return p;
}

} // namespace starbench::plan_testing
