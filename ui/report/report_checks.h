#pragma once

#include "core/campaign/campaign_result.h"
#include "ui/report/report_model.h"

#include <string>

namespace starbench::ui {

// The X and Y checks of a per-axis quantity `prefix` + axis + `suffix` ("rate.noise.",
// "@1deg_s"), if limits were given: "X PASS (3σ 1.2 ≤ 2), Y FAIL (…)", good when every
// check passes and bad when one fails; a dash when neither axis has a limit.
ReportCell axisChecksCell(const CampaignResult &r, const std::string &prefix, const std::string &suffix);

} // namespace starbench::ui
