#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_result.h"

#include <optional>
#include <string>
#include <vector>

namespace starbench {

// One reported figure of a campaign, by its quantity name, at its sigma level.
struct ResultFigure {
    std::string quantity;    // "te_single.x", "hsfe.y", "lsfe.x", "lsfe_3sigma.x", "n_star.z", ...
    std::string label;       // for tables: "TE single star X"
    std::string ecss_term;   // ECSS-E-ST-60-20C: temporal noise, pixel spatial error, FOV spatial error, bias
    double value_arcsec = 0.0;
    bool has_interval = false;
    ConfidenceInterval interval_arcsec;
    SigmaLevel level = SigmaLevel::Three;       // what value_arcsec and the interval are
    std::optional<double> degrees_of_freedom;   // of the interval (not stored in the JSON)
    // The size of a 2-D error (the total angle, the mean error angle, the bias vector's
    // length), not a component along an axis: not of the kind of the X and Y figures.
    bool magnitude = false;
    // Computed from a model, not measured: the roll from a stated star layout. It has no
    // interval; `model` says what the model assumed.
    bool model_based = false;
    std::string model;
    // The limiting magnitude (sensitivity.limiting_magnitude): value_arcsec holds a
    // magnitude, and its limit is one the value must reach (at least as faint).
    const char *unit = "arcsec";
    bool at_least = false;
};

// The figure's value at 3 sigma, which a specification limit is compared with: the value
// of a 3-sigma figure, 3 x that of a 1-sigma one; none for a mean or a mixed figure.
std::optional<double> threeSigmaValue(const ResultFigure &figure);

// Every figure the result holds, in report order.
std::vector<ResultFigure> resultFigures(const CampaignResult &result);

// The figures that have a limit, checked like with like: a limit is a 3-sigma figure and is
// compared with the figure's 3-sigma value (threeSigmaValue); a limit on a mean (bias.x,
// bias.y) bounds its size. Throws std::invalid_argument as validateSpecificationLimits.
std::vector<SpecificationCheck> checkSpecification(const CampaignResult &result, const SpecificationLimits &limits);

// Refuses (std::invalid_argument, naming the quantity and what to use instead) a limit on
// a quantity no procedure reports, a limit that is not positive and finite, and a limit on
// a figure that has no 3-sigma value under these options (the combination under the
// paper's mixed convention).
void validateSpecificationLimits(const SpecificationLimits &limits, const AnalysisOptions &options);

// The level of a quantity's figure under these options (every quantity of knownQuantities).
SigmaLevel quantityLevel(const std::string &quantity, const AnalysisOptions &options);

// "combination.convention" values: "3sigma" (AllThreeSigma), "paper".
const char *combinationConventionName(CombinationConvention convention);

// All quantity names a limit may name. The mean error angle (lsfe.mean_angle) is reported
// but takes no limit; the former name bias.total is refused (limitRefusal).
std::vector<std::string> knownQuantities();

// Why a limit on `quantity` is refused, naming what to use instead, or nothing when the
// name is one of knownQuantities().
std::optional<std::string> limitRefusal(const std::string &quantity);

} // namespace starbench
