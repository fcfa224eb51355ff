#pragma once

#include "core/campaign/campaign_result.h"

#include <string>
#include <vector>

namespace starbench {

// Applies "name=value" to the options, e.g. "hsfe.trend_order=2", "lsfe.estimate_camera=false",
// "te_static.polynomial_order=0", "combination.stars=9". Throws std::invalid_argument naming
// the option when the name is unknown or the value is not of its type or out of range.
void applyAnalysisOption(AnalysisOptions &options, const std::string &assignment);

// The names applyAnalysisOption accepts, with their current values, for help and reports.
std::vector<std::pair<std::string, std::string>> describeAnalysisOptions(const AnalysisOptions &options);

} // namespace starbench
