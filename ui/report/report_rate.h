#pragma once

#include "core/campaign/campaign_result.h"
#include "ui/report/report_model.h"

namespace starbench::ui {

// The angular-rate section (beyond the method): the lag as a time offset and its check,
// where tracking is lost, and the sweeps rate by rate and axis (tracked share, mean
// error and lag, 3 sigma noise about the fitted motion, each rate's noise limits).
ReportSection rateSection(const CampaignResult &result);

} // namespace starbench::ui
