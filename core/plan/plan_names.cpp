#include "core/plan/plan.h"

#include <stdexcept>

namespace starbench {

std::vector<Procedure> partsOf(Procedure procedure)
{
    switch (procedure) {
    case Procedure::TeStatic:
    case Procedure::TeSingle:
    case Procedure::Hsfe:
    case Procedure::Lsfe:
        return {procedure};
    case Procedure::Acceptance:
        return {Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe, Procedure::Lsfe};
    }
    throw std::invalid_argument("procedure: not one of the plan's procedures (value "
                                + std::to_string(static_cast<int>(procedure)) + ")");
}

std::string stepKindName(StepKind kind)
{
    return kind == StepKind::AttitudeSeries ? "attitude-series" : "star-captures";
}

std::optional<StepKind> stepKindFromName(std::string_view name)
{
    if (name == "attitude-series")
        return StepKind::AttitudeSeries;
    if (name == "star-captures")
        return StepKind::StarCaptures;
    return std::nullopt;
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
