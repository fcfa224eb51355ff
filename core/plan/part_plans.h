#pragma once

#include "core/plan/plan.h"
#include "core/plan/plan_geometry.h"
#include "core/plan/sampling.h"

#include <cstdint>
#include <vector>

namespace starbench {

// One HSFE route as planned: `steps` spot positions from `start`, `step_px` apart along
// detector X (routes 1-3) or detector Y (routes 4-6). (Not core/analysis's HsfeRoute, the
// measured steps of a route: one name for two types would break the one-definition rule.)
struct PlannedHsfeRoute {
    int route_id = 0;
    bool along_x = true;
    SpotPixel start;
    double step_px = 0.0;
    int steps = 0;

    SpotPixel pointAt(int step) const
    {
        return along_x ? SpotPixel{start.x_px + step * step_px, start.y_px}
                       : SpotPixel{start.x_px, start.y_px + step * step_px};
    }
};

// The six routes over `region` (docs/PLANS.md): the region is cut into 3 x 3 cells; the
// X routes sit in the diagonal cells (0,0), (1,1), (2,2), the Y routes in (0,1), (1,2),
// (2,0) (column, row), so every row and every column holds one route of each axis. Each
// route is centred in its cell; the k-th route of an axis (k = 0, 1, 2) starts at the
// sub-pixel phase k/3 along its axis and (2k+1)/6 across it.
std::vector<PlannedHsfeRoute> hsfeRouteLayout(const HsfeParameters &parameters, const PixelBox &region);

// The steps of one part, in generated order, indices and `part` left to buildPlan.
std::vector<PlanStep> teStaticSteps(const TeStaticParameters &parameters);
std::vector<PlanStep> teSingleSteps(const TeSingleParameters &parameters, const PlanGeometry &geometry,
                                    std::uint64_t seed);
std::vector<PlanStep> hsfeSteps(const HsfeParameters &parameters, const PlanGeometry &geometry);
std::vector<PlanStep> lsfeSteps(const LsfeParameters &parameters, const PlanGeometry &geometry,
                                std::uint64_t seed);

// The sensitivity ladder: for each field position (centre first), one step per magnitude,
// brightest first.
std::vector<SpotPixel> sensitivityPositions(const SensitivityParameters &parameters, const PlanGeometry &geometry);
std::vector<PlanStep> sensitivitySteps(const SensitivityParameters &parameters, const PlanGeometry &geometry);

// One rate sweep's layout on this instrument: the ramp to the rate (rate^2 / 2a), the
// table angle either side of the centre that keeps the star in the central field
// fraction, and how many samples (one an exposure) fit at constant speed in one crossing.
struct RateSweepLayout {
    double ramp_deg = 0.0;
    double field_half_deg = 0.0;
    int samples_per_crossing = 0;  // < 1: the rate crosses the field too fast
};
RateSweepLayout rateSweepLayout(double rate_deg_s, RateAxis axis, double field_fraction, const PlanGeometry &geometry,
                                const PlanInstrument &instrument);
// The time between a rate step's captures: one exposure (the captures are back to back).
double rateSampleIntervalS(const PlanInstrument &instrument);
// The sweeps: for each axis and rate, the crossings that hold its samples.
std::vector<PlanStep> rateSteps(const RateParameters &parameters, const PlanGeometry &geometry,
                                const PlanInstrument &instrument);
// The thermal profile: for each plateau in order, one step per field position (placed as
// the sensitivity ladder's), each carrying the plateau's setpoint.
std::vector<PlanStep> thermalSteps(const ThermalParameters &parameters, const PlanGeometry &geometry);

// The drift reference of HSFE and LSFE: the star at the detector's centre, `captures`
// centroids, marked drift_reference.
PlanStep driftReferenceStep(const PlanGeometry &geometry, int captures);

// `steps` with a visit of `reference` before the first, after every `every` steps and
// after the last, so that each step lies between two visits no more than `every` steps
// apart. `every` = 0 gives `steps` unchanged.
std::vector<PlanStep> withDriftReferences(const std::vector<PlanStep> &steps, int every, const PlanStep &reference);

} // namespace starbench
