#include "core/campaign/campaign_analysis.h"

#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_parts.h"
#include "core/geometry/star_geometry.h"
#include "core/plan/plan.h"

#include <algorithm>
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
    return {makeErrorFigure(hsfe.x->three_sigma, hsfe.x->interval_degrees_of_freedom, level),
            makeErrorFigure(hsfe.y->three_sigma, hsfe.y->interval_degrees_of_freedom, level)};
}

// The LSFE term of formula 14 at the convention's level: 3 x formula 12 (3 sigma, as TE
// and HSFE are) by default, formula 12 as it stands (1 sigma) under the paper's convention.
AxisErrorFigures lsfeFigures(const LsfeResult &lsfe, double level, CombinationConvention convention)
{
    const double factor = convention == CombinationConvention::Paper ? 1.0 : 3.0;
    return {makeErrorFigure(factor * lsfe.x.lsfe, lsfe.x.lsfe_degrees_of_freedom, level),
            makeErrorFigure(factor * lsfe.y.lsfe, lsfe.y.lsfe_degrees_of_freedom, level)};
}

// Runs one part's analysis; when its data cannot support it, the part is reported as not
// analysed with the reason, `discard` clears what it may have left half filled, and the
// other parts go on. Only the analyses' refusals (logic errors: std::invalid_argument
// naming what was wrong) are caught: a failure to read the session, or to allocate,
// still ends the whole analysis.
template <typename Analyse, typename Discard>
void analysePart(const std::string &part, CampaignResult &result, Analyse analyse, Discard discard)
{
    try {
        analyse();
    } catch (const std::logic_error &e) {
        discard();
        // The part's own name is already in the table's column: drop it from the message.
        std::string reason = e.what();
        const std::string prefix = part + " analysis: ";
        if (reason.rfind(prefix, 0) == 0)
            reason.erase(0, prefix.size());
        result.not_analysed.push_back({part, reason});
    }
}

// Why formula 14 cannot be formed although the plan has TE single, HSFE and LSFE.
std::string combinationGap(const CampaignResult &result)
{
    std::string missing;
    const auto add = [&missing](const char *what) { missing += (missing.empty() ? "" : ", ") + std::string(what); };
    if (!result.te_single)
        add("TE single star");
    if (!result.hsfe || !result.hsfe->x)
        add("HSFE X");
    if (!result.hsfe || !result.hsfe->y)
        add("HSFE Y");
    if (!result.lsfe)
        add("LSFE");
    return missing.empty() ? std::string() : "formula 14 needs " + missing + ", which could not be analysed";
}

} // namespace

bool resultIsIncomplete(const CampaignResult &result)
{
    return !result.not_analysed.empty() || !incompleteParts(result).empty();
}

UnitVerdict unitVerdictOf(const CampaignResult &result)
{
    const bool a_check_fails =
        std::any_of(result.checks.begin(), result.checks.end(), [](const SpecificationCheck &c) { return !c.pass; });
    if (a_check_fails)
        return UnitVerdict::Fail;
    if (resultIsIncomplete(result))
        return UnitVerdict::Incomplete;
    return result.checks.empty() ? UnitVerdict::NoLimits : UnitVerdict::Pass;
}

std::string unitVerdictName(UnitVerdict verdict)
{
    switch (verdict) {
    case UnitVerdict::Pass:
        return "PASS";
    case UnitVerdict::Fail:
        return "FAIL";
    case UnitVerdict::Incomplete:
        return "INCOMPLETE";
    case UnitVerdict::NoLimits:
        return "NO VERDICT";
    }
    return "NO VERDICT";
}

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
    validateSpecificationLimits(limits, options);  // before the work, not after it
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

    const bool has_te_single = planHasPart(planned, Procedure::TeSingle);
    const bool has_hsfe = planHasPart(planned, Procedure::Hsfe);
    const bool has_lsfe = planHasPart(planned, Procedure::Lsfe);
    if (has_te_single)
        analysePart(
            "te-single", result, [&] { analyseTeSinglePart(data, options, result); },
            [&] {
                result.te_single.reset();
                result.te_positions.clear();
            });
    if (planHasPart(planned, Procedure::TeStatic))
        analysePart(
            "te-static", result, [&] { analyseTeStaticPart(data, options, result); },
            [&] {
                result.te_static.reset();
                result.te_static_star_count = 0;
            });
    if (has_hsfe)
        analysePart("hsfe", result, [&] { analyseHsfePart(data, options, result); }, [&] { result.hsfe.reset(); });
    if (planHasPart(planned, Procedure::Sensitivity))
        analysePart("sensitivity", result, [&] { analyseSensitivityPart(data, options, result); },
                    [&] { result.sensitivity.reset(); });
    if (planHasPart(planned, Procedure::Rate))
        analysePart("rate", result, [&] { analyseRatePart(data, options, result); }, [&] { result.rate.reset(); });
    if (planHasPart(planned, Procedure::Thermal))
        analysePart("thermal", result, [&] { analyseThermalPart(data, options, result); },
                    [&] { result.thermal.reset(); });
    if (has_lsfe)  // the last use of the data: LSFE moves its centroids out
        analysePart(
            "lsfe", result, [&] { analyseLsfePart(std::move(data), options, result); }, [&] { result.lsfe.reset(); });

    if (has_te_single && has_hsfe && has_lsfe) {
        const std::string gap = combinationGap(result);
        if (!gap.empty()) {
            result.not_analysed.push_back({"combination", gap});
        } else {
            analysePart(
                "combination", result,
                [&] {
                    const double level = options.te_single.confidence_level;
                    // The layout behind the roll: a file's stars (and their count), or
                    // combination.stars drawn uniformly over the field.
                    const StarLayout &layout = options.star_layout;
                    const bool from_file = layout.source == StarLayoutSource::File;
                    const std::vector<Eigen::Vector3d> stars =
                        from_file ? layout.directions
                                  : uniformStarGeometry(options.combination_star_count,
                                                        Angle::degrees(planned.instrument.field_of_view_deg),
                                                        layout.seed);
                    result.budget = combineErrorBudget(result.te_single->three_sigma_figures,
                                                       hsfeFigures(*result.hsfe, level),
                                                       lsfeFigures(*result.lsfe, options.lsfe.confidence_level,
                                                                   options.combination_convention),
                                                       static_cast<int>(stars.size()), stars);
                },
                [&] { result.budget.reset(); });
        }
    }
    result.checks = checkSpecification(result, limits);
    return result;
}

} // namespace starbench
