#pragma once

#include "core/campaign/campaign_result.h"
#include "ui/report/report_model.h"

namespace starbench::ui {

// The thermal stability section (beyond the method): the thermo-elastic error as the bias
// against the sensor's temperature, per axis the coefficient with its interval and check,
// the quadratic fit and the hysteresis between the legs, then the plateaus in order.
ReportSection thermalSection(const CampaignResult &result);

} // namespace starbench::ui
