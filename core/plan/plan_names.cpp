#include "core/plan/procedure_names.h"

#include <stdexcept>

namespace starbench {

std::vector<Procedure> partsOf(Procedure procedure)
{
    switch (procedure) {
    case Procedure::TeStatic:
    case Procedure::TeSingle:
    case Procedure::Hsfe:
    case Procedure::Lsfe:
    case Procedure::Sensitivity:
    case Procedure::Rate:
    case Procedure::Thermal:
        return {procedure};
    case Procedure::Acceptance:
        return {Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe, Procedure::Lsfe};
    }
    throw std::invalid_argument("procedure: not one of the plan's procedures (value "
                                + std::to_string(static_cast<int>(procedure)) + ")");
}

std::vector<Procedure> partsOf(const PlanParameters &parameters)
{
    std::vector<Procedure> parts = partsOf(parameters.procedure);
    if (parameters.procedure == Procedure::Acceptance)
        parts.insert(parts.end(), parameters.acceptance_include.begin(), parameters.acceptance_include.end());
    return parts;
}

std::string stepKindName(StepKind kind)
{
    return std::string(kStepKindNames.name(kind));
}

std::optional<StepKind> stepKindFromName(std::string_view name)
{
    return kStepKindNames.find(name);
}

std::string rateAxisName(RateAxis axis)
{
    return std::string(kRateAxisNames.name(axis));
}

std::string centroidSourceName(CentroidSource source)
{
    switch (source) {
    case CentroidSource::Pixels:
        return "pixels";
    case CentroidSource::Reported:
        return "reported";
    case CentroidSource::None:
        break;
    }
    return "none";
}

} // namespace starbench
