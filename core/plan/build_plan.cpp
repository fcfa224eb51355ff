#include "core/plan/plan.h"

#include "core/plan/part_plans.h"
#include "core/plan/plan_geometry.h"
#include "core/plan/visit_order.h"

namespace starbench {
namespace {

std::vector<PlanStep> partSteps(Procedure part, const PlanParameters &p, const PlanGeometry &geometry,
                                const PlanInstrument &instrument)
{
    switch (part) {
    case Procedure::TeStatic:
        return teStaticSteps(p.te_static);
    case Procedure::TeSingle:
        return teSingleSteps(p.te_single, geometry, partSeed(p.seed, part));
    case Procedure::Hsfe:
        return hsfeSteps(p.hsfe, geometry);
    case Procedure::Lsfe:
        return lsfeSteps(p.lsfe, geometry, partSeed(p.seed, part));
    case Procedure::Sensitivity:
        return sensitivitySteps(p.sensitivity, geometry);
    case Procedure::Rate:
        return rateSteps(p.rate, geometry, instrument);
    case Procedure::Thermal:
        return thermalSteps(p.thermal, geometry);
    case Procedure::Acceptance:
        break;
    }
    return {};
}

// Random positions are reordered; the static series has no moves and the HSFE routes
// must be walked step by step in route order.
bool isReordered(Procedure part)
{
    return part == Procedure::TeSingle || part == Procedure::Lsfe;
}

} // namespace

Plan buildPlan(const PlanParameters &parameters, const PlanInstrument &instrument)
{
    validatePlanInstrument(instrument);
    validatePlanParameters(parameters, instrument);
    const PlanGeometry geometry(instrument);

    Plan plan;
    plan.parameters = parameters;
    plan.instrument = instrument;
    for (Procedure part : partsOf(parameters)) {
        std::vector<PlanStep> steps = partSteps(part, parameters, geometry, instrument);
        if (parameters.optimise_order && isReordered(part))
            plan.ordering.push_back(orderForShortTravel(steps, part, instrument));
        // After the ordering: the visits keep their place in time, every K points of the path.
        if (part == Procedure::Hsfe)
            steps = withDriftReferences(steps, parameters.hsfe.reference_every,
                                        driftReferenceStep(geometry, parameters.hsfe.captures_per_step));
        else if (part == Procedure::Lsfe)
            steps = withDriftReferences(steps, parameters.lsfe.reference_every,
                                        driftReferenceStep(geometry, parameters.lsfe.captures));
        for (PlanStep &step : steps) {
            step.part = part;
            step.index = static_cast<int>(plan.steps.size());
            plan.steps.push_back(step);
        }
    }
    return plan;
}

} // namespace starbench
