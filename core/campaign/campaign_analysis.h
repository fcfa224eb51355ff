#pragma once

#include "core/campaign/campaign_result.h"
#include "core/session/session_store.h"

#include <map>
#include <string>

namespace starbench {

// Specification limits, 3 sigma in arcsec, by quantity name ("te_single.x", "hsfe.y",
// "lsfe.x", "bias.total", "te_static.z", "combined.x", "n_star.y", ...). A quantity with no
// limit is reported without pass/fail.
using SpecificationLimits = std::map<std::string, double>;

// Analyses a session's raw data with the method's formulas: every part of its plan that
// has committed steps (te-single, te-static, hsfe, lsfe), then the combination when TE,
// HSFE and LSFE are all present. Skipped steps and lost captures are left out and noted.
// Throws std::invalid_argument when the session's plan cannot be read or a part has too
// little data for its analysis (the message names the part and the reason).
CampaignResult analyseSession(const Session &session, const AnalysisOptions &options = {},
                              const SpecificationLimits &limits = {});

} // namespace starbench
