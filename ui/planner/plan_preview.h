#pragma once

#include "core/plan/plan.h"
#include "ui/planner/plan_statistics.h"

#include <QString>
#include <memory>

namespace starbench::ui {

// Columns and rows of the LSFE coverage heat-map.
inline constexpr int kCoverageCells = 16;

// A plan built from valid parameters, its dry run and its LSFE coverage: what the
// planner shows. `error` is buildPlan's refusal when it refused (then nothing else is set).
struct PlanPreview {
    std::shared_ptr<const Plan> plan;
    DryRunReport report;
    CoverageGrid coverage;
    QString error;
};

// Builds, dry-runs and counts; never throws. Safe on any thread.
PlanPreview computePlanPreview(const PlanParameters &parameters, const PlanInstrument &instrument);

// How many table positions the parameters ask for (a cheap estimate of the plan's size,
// to decide whether to build it on the UI thread).
long long plannedPositions(const PlanParameters &parameters);

// The readout: "passes" or "rejected", the reasons, warnings, duration, travel, steps.
QString dryRunSummary(const PlanPreview &preview);
// "5 h 26 min 10 s".
QString durationText(double seconds);

} // namespace starbench::ui
