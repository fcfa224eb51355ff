#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_result.h"

#include <string>
#include <vector>

namespace starbench {

// One reported figure of a campaign, by its quantity name.
struct ResultFigure {
    std::string quantity;    // "te_single.x", "hsfe.y", "lsfe.x", "bias.total", "n_star.z", ...
    std::string label;       // for tables: "TE single star X"
    std::string ecss_term;   // ECSS-E-ST-60-20C: temporal noise, pixel spatial error, FOV spatial error, bias
    double value_arcsec = 0.0;
    bool has_interval = false;
    ConfidenceInterval interval_arcsec;
};

// Every figure the result holds, in report order.
std::vector<ResultFigure> resultFigures(const CampaignResult &result);

// The figures that have a limit, checked (value <= limit passes). Throws
// std::invalid_argument for a limit on a quantity no procedure reports, or a limit that
// is not positive and finite.
std::vector<SpecificationCheck> checkSpecification(const CampaignResult &result, const SpecificationLimits &limits);

// All quantity names a limit may name.
std::vector<std::string> knownQuantities();

} // namespace starbench
