#pragma once

#include "core/campaign/campaign_result.h"
#include "core/plan/plan.h"
#include "core/session/session_store.h"
#include "core/units/pixel_scale.h"

#include <map>
#include <vector>

namespace starbench {

// A session's raw data as the part analyses use it: the plan's steps with their outcome
// and records, grouped by step.
struct SessionData {
    Plan plan;
    std::map<int, StepOutcome> outcomes;                  // by step index
    std::map<int, std::vector<CaptureRecord>> captures;   // by step index
    std::vector<AttitudeRecord> attitudes;

    static SessionData load(const Session &session, const Plan &plan);
    // The steps of one part that ran to completion, in plan order; the others are noted.
    std::vector<const PlanStep *> doneSteps(Procedure part, std::vector<std::string> &notes) const;
    // Planned and done steps of every part of the plan, in plan order.
    std::vector<PartCompleteness> completeness() const;
};

PixelScale pixelScaleOf(const PlanInstrument &instrument);

// Each fills its part of `result` (and its notes); throws std::invalid_argument naming the
// part when its data cannot support the analysis.
void analyseTeSinglePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseTeStaticPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseHsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseLsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);

} // namespace starbench
