#include "core/campaign/campaign_analysis.h"

#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_parts.h"
#include "core/plan/plan.h"

#include <stdexcept>
#include <utility>

namespace starbench {
namespace {

bool planHasPart(const Plan &plan, Procedure part)
{
    for (const PlanStep &step : plan.steps)
        if (step.part == part)
            return true;
    return false;
}

AxisErrorFigures hsfeFigures(const HsfeResult &hsfe, double level)
{
    return {makeErrorFigure(hsfe.x->three_sigma, hsfe.x->degrees_of_freedom, level),
            makeErrorFigure(hsfe.y->three_sigma, hsfe.y->degrees_of_freedom, level)};
}

AxisErrorFigures lsfeFigures(const LsfeResult &lsfe, double level)
{
    const double dof = static_cast<double>(lsfe.position_count - 1);
    return {makeErrorFigure(lsfe.x.lsfe, dof, level), makeErrorFigure(lsfe.y.lsfe, dof, level)};
}

} // namespace

std::vector<PartCompleteness> incompleteParts(const CampaignResult &result)
{
    std::vector<PartCompleteness> incomplete;
    for (const PartCompleteness &part : result.completeness)
        if (part.share() < result.options.min_valid_share)
            incomplete.push_back(part);
    return incomplete;
}

CampaignResult analyseSession(const Session &session, const AnalysisOptions &options,
                              const SpecificationLimits &limits)
{
    const std::string procedure = session.header().procedure;
    Plan plan;
    try {
        plan = planFromJson(session.planJson());
    } catch (const std::exception &e) {
        throw std::invalid_argument(std::string("session ") + session.path() + ": its plan cannot be read: "
                                    + e.what());
    }
    SessionData data = SessionData::load(session, std::move(plan));
    const Plan &planned = data.plan;  // LSFE's move below takes only the centroids

    CampaignResult result;
    result.procedure = procedure;
    result.options = options;
    result.pixel_angle_arcsec = pixelScaleOf(planned.instrument).pixelAngle().inArcseconds();
    result.completeness = data.completeness();

    if (planHasPart(planned, Procedure::TeSingle))
        analyseTeSinglePart(data, options, result);
    if (planHasPart(planned, Procedure::TeStatic))
        analyseTeStaticPart(data, options, result);
    if (planHasPart(planned, Procedure::Hsfe))
        analyseHsfePart(data, options, result);
    if (planHasPart(planned, Procedure::Lsfe))
        analyseLsfePart(std::move(data), options, result);  // the last use of the data

    if (result.te_single && result.hsfe && result.hsfe->x && result.hsfe->y && result.lsfe) {
        const double level = options.te_single.confidence_level;
        const std::vector<Eigen::Vector3d> stars =
            uniformStarGeometry(options.combination_star_count, Angle::degrees(planned.instrument.field_of_view_deg),
                                options.star_geometry_seed);
        result.budget = combineErrorBudget(result.te_single->three_sigma_figures, hsfeFigures(*result.hsfe, level),
                                           lsfeFigures(*result.lsfe, options.lsfe.confidence_level),
                                           options.combination_star_count, stars);
    }
    result.checks = checkSpecification(result, limits);
    return result;
}

} // namespace starbench
