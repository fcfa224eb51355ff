#pragma once

#include "core/campaign/campaign_result.h"
#include "core/session/session_store.h"

#include <map>
#include <string>

namespace starbench {

// Specification limits, 3 sigma in arcsec, by quantity name ("te_single.x", "hsfe.y",
// "lsfe.x", "bias.x", "te_static.z", "combined.x", "n_star.y", ...), each compared with its
// figure's 3-sigma value (checkSpecification). A quantity with no limit is reported without
// pass/fail.
using SpecificationLimits = std::map<std::string, double>;

// Analyses a session's raw data with the method's formulas: every part of its plan
// (te-single, te-static, hsfe, lsfe), each on its own, then the combination when the plan
// has TE single, HSFE and LSFE. Skipped steps and lost captures are left out and noted. A
// part whose data cannot support its analysis (too little data, a guard that refuses it)
// is listed in `not_analysed` with the reason, and the other parts keep their figures;
// the combination is not analysed when one of its terms is missing.
// Throws std::invalid_argument when the session's plan cannot be read or a limit is refused
// (validateSpecificationLimits, checked first), and SessionError when the session cannot be
// read.
CampaignResult analyseSession(const Session &session, const AnalysisOptions &options = {},
                              const SpecificationLimits &limits = {});

} // namespace starbench
