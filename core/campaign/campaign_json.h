#pragma once

#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_result.h"

#include <string>
#include <vector>

namespace starbench {

// The version of the result schema written; the reader also takes version 1.
inline constexpr int kResultSchemaVersion = 2;

// The result as JSON, schema "starbench.result" (docs/RESULTS.md): the figures with their
// intervals and ECSS terms, the checks, the notes, the parts not analysed and why, the
// options and the details of each part. `software_version` and `created_utc` say what produced it and when.
std::string campaignResultToJson(const CampaignResult &result, const std::string &software_version,
                                 const std::string &created_utc);

// The figures and checks of a stored result, for showing it beside a new analysis.
// Throws std::invalid_argument naming the field when the JSON is not a version-1 or -2 result.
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
