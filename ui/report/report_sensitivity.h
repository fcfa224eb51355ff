#pragma once

#include "core/campaign/campaign_result.h"
#include "ui/report/report_model.h"

namespace starbench::ui {

// The sensitivity section (beyond the method): the limiting magnitude and its check, and
// the ladder rung by rung (detection probability with its Wilson interval, NEA beside
// the Cramer-Rao bound, and each rung's NEA limits).
ReportSection sensitivitySection(const CampaignResult &result);

} // namespace starbench::ui
