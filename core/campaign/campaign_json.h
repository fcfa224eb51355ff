#pragma once

#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_result.h"

#include <string>
#include <vector>

namespace starbench {

// The version of the result schema written; the reader also takes versions 1 to 3.
// Version 3: every figure and check states its sigma level, the LSFE is also reported at
// 3 sigma, a check compares at 3 sigma, and the combination is at 3 sigma by default.
// Version 4: the intervals of TE single, HSFE and LSFE are no longer the normal-theory
// chi-square ones (between positions, noise about the S-curve, fourth moments), and the
// LSFE's camera holds the principal point unless the grid separates it from the mounting
// rotation (details.lsfe.camera states which).
inline constexpr int kResultSchemaVersion = 4;

// The result as JSON, schema "starbench.result" (docs/RESULTS.md): the figures with their
// intervals and ECSS terms, the checks, the notes, the parts not analysed and why, the
// options and the details of each part. `software_version` and `created_utc` say what produced it and when.
std::string campaignResultToJson(const CampaignResult &result, const std::string &software_version,
                                 const std::string &created_utc);

// The figures and checks of a stored result, for showing it beside a new analysis.
// Throws std::invalid_argument naming the field when the JSON is not a version 1-4 result.
// A version-1 or -2 result has no stored levels: each figure gets the level it had then
// (TE, HSFE 3 sigma; LSFE 1 sigma; biases means; the combination mixed).
struct StoredResult {
    std::string procedure;
    std::string software_version;
    std::string created_utc;
    std::vector<std::pair<std::string, std::string>> options;
    std::vector<ResultFigure> figures;
    std::vector<SpecificationCheck> checks;
    std::vector<std::string> notes;
    std::vector<PartFailure> not_analysed;  // empty in a version-1 result
};
StoredResult storedResultFromJson(const std::string &json);

} // namespace starbench
