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

void add(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term, double value,
         const ConfidenceInterval *interval)
{
    ResultFigure f;
    f.quantity = std::move(quantity);
    f.label = std::move(label);
    f.ecss_term = term;
    f.value_arcsec = value;
    if (interval) {
        f.has_interval = true;
        f.interval_arcsec = *interval;
    }
    out.push_back(std::move(f));
}

void addFigure(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term,
               const ErrorFigure &figure)
{
    add(out, std::move(quantity), std::move(label), term, figure.three_sigma.inArcseconds(), &figure.interval_arcsec);
}

} // namespace

std::vector<ResultFigure> resultFigures(const CampaignResult &r)
{
    std::vector<ResultFigure> out;
    if (r.te_single) {
        addFigure(out, "te_single.x", "TE single star X", kTemporal, r.te_single->three_sigma_figures.x);
        addFigure(out, "te_single.y", "TE single star Y", kTemporal, r.te_single->three_sigma_figures.y);
        const std::string n = std::to_string(r.te_single->equivalent_star_count);
        addFigure(out, "te_equivalent.x", "TE " + n + " stars X", kTemporal, r.te_single->equivalent_three_sigma.x);
        addFigure(out, "te_equivalent.y", "TE " + n + " stars Y", kTemporal, r.te_single->equivalent_three_sigma.y);
    }
    if (r.te_static) {
        addFigure(out, "te_static.x", "TE static pattern X", kTemporal, r.te_static->x.three_sigma);
        addFigure(out, "te_static.y", "TE static pattern Y", kTemporal, r.te_static->y.three_sigma);
        addFigure(out, "te_static.z", "TE static pattern Z", kTemporal, r.te_static->z.three_sigma);
    }
    if (r.hsfe) {
        if (r.hsfe->x)
            add(out, "hsfe.x", "HSFE X", kPixel, r.hsfe->x->three_sigma.inArcseconds(), &r.hsfe->x->three_sigma_arcsec);
        if (r.hsfe->y)
            add(out, "hsfe.y", "HSFE Y", kPixel, r.hsfe->y->three_sigma.inArcseconds(), &r.hsfe->y->three_sigma_arcsec);
    }
    if (r.lsfe) {
        add(out, "lsfe.x", "LSFE X", kFov, r.lsfe->x.lsfe.inArcseconds(), &r.lsfe->x.lsfe_arcsec);
        add(out, "lsfe.y", "LSFE Y", kFov, r.lsfe->y.lsfe.inArcseconds(), &r.lsfe->y.lsfe_arcsec);
        add(out, "lsfe.total", "LSFE total angle", kFov, r.lsfe->total.lsfe.inArcseconds(), &r.lsfe->total.lsfe_arcsec);
        add(out, "bias.x", "bias X", kBias, r.lsfe->x.bias.inArcseconds(), nullptr);
        add(out, "bias.y", "bias Y", kBias, r.lsfe->y.bias.inArcseconds(), nullptr);
        add(out, "bias.total", "bias total angle", kBias, r.lsfe->total.bias.inArcseconds(), nullptr);
    }
    if (r.budget) {
        addFigure(out, "combined.x", "single star X", kTotal, r.budget->single_star.x);
        addFigure(out, "combined.y", "single star Y", kTotal, r.budget->single_star.y);
        const std::string n = std::to_string(r.budget->star_count);
        addFigure(out, "n_star.x", n + " stars X", kTotal, r.budget->n_star.x);
        addFigure(out, "n_star.y", n + " stars Y", kTotal, r.budget->n_star.y);
        addFigure(out, "n_star.z", n + " stars Z (geometry)", kTotal, r.budget->geometry.z);
    }
    return out;
}

std::vector<std::string> knownQuantities()
{
    return {"te_single.x", "te_single.y", "te_equivalent.x", "te_equivalent.y", "te_static.x", "te_static.y",
            "te_static.z", "hsfe.x", "hsfe.y", "lsfe.x", "lsfe.y", "lsfe.total", "bias.x", "bias.y",
            "bias.total", "combined.x", "combined.y", "n_star.x", "n_star.y", "n_star.z"};
}

std::vector<SpecificationCheck> checkSpecification(const CampaignResult &result, const SpecificationLimits &limits)
{
    const std::vector<std::string> known = knownQuantities();
    for (const auto &[quantity, limit] : limits) {
        if (std::find(known.begin(), known.end(), quantity) == known.end())
            throw std::invalid_argument("specification limit for unknown quantity \"" + quantity + "\"");
        if (!(std::isfinite(limit) && limit > 0.0))
            throw std::invalid_argument("specification limit for " + quantity + " must be positive, got "
                                        + std::to_string(limit));
    }
    std::vector<SpecificationCheck> checks;
    for (const ResultFigure &f : resultFigures(result)) {
        const auto it = limits.find(f.quantity);
        if (it == limits.end())
            continue;
        // A bias is signed; its size is what the limit bounds.
        const double value = std::abs(f.value_arcsec);
        checks.push_back({f.quantity, f.ecss_term, f.value_arcsec, it->second, value <= it->second});
    }
    return checks;
}

} // namespace starbench
