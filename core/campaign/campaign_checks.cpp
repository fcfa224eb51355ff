#include "core/campaign/campaign_checks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace starbench {
namespace {

constexpr const char *kTemporal = "temporal noise";
constexpr const char *kPixel = "pixel spatial error";
constexpr const char *kFov = "FOV spatial error";
constexpr const char *kBias = "bias";
constexpr const char *kTotal = "total (TE + HSFE + LSFE)";

ResultFigure &add(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term,
                  SigmaLevel level, double value, const ConfidenceInterval *interval,
                  std::optional<double> degrees_of_freedom = std::nullopt)
{
    ResultFigure f;
    f.quantity = std::move(quantity);
    f.label = std::move(label);
    f.ecss_term = term;
    f.level = level;
    f.value_arcsec = value;
    if (interval) {
        f.has_interval = true;
        f.interval_arcsec = *interval;
        f.degrees_of_freedom = degrees_of_freedom;
    }
    out.push_back(std::move(f));
    return out.back();
}

void addFigure(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term,
               SigmaLevel level, const ErrorFigure &figure)
{
    add(out, std::move(quantity), std::move(label), term, level, figure.three_sigma.inArcseconds(),
        &figure.interval_arcsec, figure.degrees_of_freedom);
}

ConfidenceInterval scaledInterval(const ConfidenceInterval &interval, double factor)
{
    return {interval.lower * factor, interval.upper * factor, interval.level};
}

// LSFE of one component as formula 12 gives it (1 sigma) and at 3 sigma.
void addLsfe(std::vector<ResultFigure> &out, const std::string &axis, const std::string &label,
             const LsfeComponent &c, double dof)
{
    add(out, "lsfe." + axis, label, kFov, SigmaLevel::One, c.lsfe.inArcseconds(), &c.lsfe_arcsec, dof);
    const ConfidenceInterval three = scaledInterval(c.lsfe_arcsec, 3.0);
    add(out, "lsfe_3sigma." + axis, label + " (3σ)", kFov, SigmaLevel::Three, 3.0 * c.lsfe.inArcseconds(), &three,
        dof);
}

SigmaLevel combinationLevel(const AnalysisOptions &options)
{
    return options.combination_convention == CombinationConvention::Paper ? SigmaLevel::Mixed : SigmaLevel::Three;
}

bool startsWith(const std::string &s, const char *prefix) { return s.rfind(prefix, 0) == 0; }

} // namespace

const char *sigmaLevelName(SigmaLevel level)
{
    switch (level) {
    case SigmaLevel::One:
        return "1sigma";
    case SigmaLevel::Three:
        return "3sigma";
    case SigmaLevel::Mixed:
        return "mixed";
    case SigmaLevel::Mean:
        return "mean";
    }
    return "?";
}

const char *sigmaLevelSymbol(SigmaLevel level)
{
    switch (level) {
    case SigmaLevel::One:
        return "1σ";
    case SigmaLevel::Three:
        return "3σ";
    case SigmaLevel::Mixed:
        return "mixed";
    case SigmaLevel::Mean:
        return "mean";
    }
    return "?";
}

SigmaLevel sigmaLevelFromName(const std::string &name)
{
    for (SigmaLevel level : {SigmaLevel::One, SigmaLevel::Three, SigmaLevel::Mixed, SigmaLevel::Mean})
        if (name == sigmaLevelName(level))
            return level;
    throw std::invalid_argument("unknown sigma level \"" + name + "\" (known: 1sigma, 3sigma, mixed, mean)");
}

const char *combinationConventionName(CombinationConvention convention)
{
    return convention == CombinationConvention::Paper ? "paper" : "3sigma";
}

std::optional<double> threeSigmaValue(const ResultFigure &figure)
{
    switch (figure.level) {
    case SigmaLevel::Three:
        return figure.value_arcsec;
    case SigmaLevel::One:
        return 3.0 * figure.value_arcsec;
    case SigmaLevel::Mixed:
    case SigmaLevel::Mean:
        return std::nullopt;
    }
    return std::nullopt;
}

std::vector<ResultFigure> resultFigures(const CampaignResult &r)
{
    std::vector<ResultFigure> out;
    constexpr SigmaLevel k3 = SigmaLevel::Three;
    if (r.te_single) {
        addFigure(out, "te_single.x", "TE single star X", kTemporal, k3, r.te_single->three_sigma_figures.x);
        addFigure(out, "te_single.y", "TE single star Y", kTemporal, k3, r.te_single->three_sigma_figures.y);
        const std::string n = std::to_string(r.te_single->equivalent_star_count);
        addFigure(out, "te_equivalent.x", "TE " + n + " stars X", kTemporal, k3, r.te_single->equivalent_three_sigma.x);
        addFigure(out, "te_equivalent.y", "TE " + n + " stars Y", kTemporal, k3, r.te_single->equivalent_three_sigma.y);
    }
    if (r.te_static) {
        addFigure(out, "te_static.x", "TE static pattern X", kTemporal, k3, r.te_static->x.three_sigma);
        addFigure(out, "te_static.y", "TE static pattern Y", kTemporal, k3, r.te_static->y.three_sigma);
        addFigure(out, "te_static.z", "TE static pattern Z", kTemporal, k3, r.te_static->z.three_sigma);
    }
    if (r.hsfe) {
        for (const std::optional<HsfeAxisResult> *axis : {&r.hsfe->x, &r.hsfe->y})
            if (*axis) {
                const bool x = (*axis)->axis == RouteAxis::X;
                add(out, x ? "hsfe.x" : "hsfe.y", x ? "HSFE X" : "HSFE Y", kPixel, k3,
                    (*axis)->three_sigma.inArcseconds(), &(*axis)->three_sigma_arcsec, (*axis)->degrees_of_freedom);
            }
    }
    if (r.lsfe) {
        const double dof = r.lsfe->position_count - 1.0;
        addLsfe(out, "x", "LSFE X", r.lsfe->x, dof);
        addLsfe(out, "y", "LSFE Y", r.lsfe->y, dof);
        addLsfe(out, "total", "LSFE total angle", r.lsfe->total, dof);
        add(out, "bias.x", "bias X", kBias, SigmaLevel::Mean, r.lsfe->x.bias.inArcseconds(), nullptr);
        add(out, "bias.y", "bias Y", kBias, SigmaLevel::Mean, r.lsfe->y.bias.inArcseconds(), nullptr);
        add(out, "bias.total", "bias total angle", kBias, SigmaLevel::Mean, r.lsfe->total.bias.inArcseconds(), nullptr);
    }
    if (r.budget) {
        const SigmaLevel level = combinationLevel(r.options);
        addFigure(out, "combined.x", "single star X", kTotal, level, r.budget->single_star.x);
        addFigure(out, "combined.y", "single star Y", kTotal, level, r.budget->single_star.y);
        const std::string n = std::to_string(r.budget->star_count);
        addFigure(out, "n_star.x", n + " stars X", kTotal, level, r.budget->n_star.x);
        addFigure(out, "n_star.y", n + " stars Y", kTotal, level, r.budget->n_star.y);
        addFigure(out, "n_star.z", n + " stars Z (geometry)", kTotal, level, r.budget->geometry.z);
    }
    return out;
}

std::vector<std::string> knownQuantities()
{
    return {"te_single.x",  "te_single.y",  "te_equivalent.x", "te_equivalent.y",   "te_static.x",
            "te_static.y",  "te_static.z",  "hsfe.x",          "hsfe.y",            "lsfe.x",
            "lsfe.y",       "lsfe.total",   "lsfe_3sigma.x",   "lsfe_3sigma.y",     "lsfe_3sigma.total",
            "bias.x",       "bias.y",       "bias.total",      "combined.x",        "combined.y",
            "n_star.x",     "n_star.y",     "n_star.z"};
}

SigmaLevel quantityLevel(const std::string &quantity, const AnalysisOptions &options)
{
    if (startsWith(quantity, "lsfe."))
        return SigmaLevel::One;
    if (startsWith(quantity, "bias."))
        return SigmaLevel::Mean;
    if (startsWith(quantity, "combined.") || startsWith(quantity, "n_star."))
        return combinationLevel(options);
    return SigmaLevel::Three;
}

void validateSpecificationLimits(const SpecificationLimits &limits, const AnalysisOptions &options)
{
    const std::vector<std::string> known = knownQuantities();
    for (const auto &[quantity, limit] : limits) {
        if (std::find(known.begin(), known.end(), quantity) == known.end())
            throw std::invalid_argument("specification limit for unknown quantity \"" + quantity + "\"");
        if (!(std::isfinite(limit) && limit > 0.0))
            throw std::invalid_argument("specification limit for " + quantity + " must be positive, got "
                                        + std::to_string(limit));
        if (quantityLevel(quantity, options) == SigmaLevel::Mixed)
            throw std::invalid_argument("specification limit for " + quantity
                                        + ": under combination.convention=paper the combination adds a 1-sigma LSFE "
                                          "to 3-sigma TE and HSFE, so it has no 3-sigma value to compare a limit "
                                          "with; use combination.convention=3sigma");
    }
}

std::vector<SpecificationCheck> checkSpecification(const CampaignResult &result, const SpecificationLimits &limits)
{
    validateSpecificationLimits(limits, result.options);
    std::vector<SpecificationCheck> checks;
    for (const ResultFigure &f : resultFigures(result)) {
        const auto it = limits.find(f.quantity);
        if (it == limits.end())
            continue;
        if (f.level == SigmaLevel::Mean) {
            // A bias is signed; its size is what the limit bounds.
            checks.push_back({f.quantity, f.ecss_term, f.value_arcsec, it->second,
                              std::abs(f.value_arcsec) <= it->second, SigmaLevel::Mean});
            continue;
        }
        const std::optional<double> three_sigma = threeSigmaValue(f);
        if (!three_sigma)  // refused above
            throw std::logic_error("specification limit for " + f.quantity + ": the figure has no 3-sigma value");
        checks.push_back({f.quantity, f.ecss_term, *three_sigma, it->second, *three_sigma <= it->second,
                          SigmaLevel::Three});
    }
    return checks;
}

} // namespace starbench
