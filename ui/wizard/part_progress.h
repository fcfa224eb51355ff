#pragma once

#include "core/campaign/campaign_result.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "core/session/session_records.h"

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <vector>

namespace starbench::ui {

enum class PartStatus { Waiting, Running, Done, Failed, Skipped };

// One line of the run page's step list: a part of the plan (te-static, te-single, hsfe,
// lsfe, in the plan's order) or the closing analysis ("analysis").
struct PartLine {
    QString key;               // the part's procedure name, or "analysis"
    PartStatus status = PartStatus::Waiting;
    int steps_total = 0;       // of a part; 0 for the analysis
    int steps_committed = 0;   // done, skipped or failed
    int steps_failed = 0;
    int steps_skipped = 0;
    QString detail;            // why it failed or was skipped, what the analysis said
};

// The step list's state while a run runs, without widgets, fed in this order: begin (the
// plan), then stepCommitted and progressed as the runner reports them, then runEnded, and
// for a finished run analysisStarted and analysisEnded. A part is waiting until the runner
// works on it, running (steps committed of total) while it does, done once all its steps
// are in with at least one done, skipped when all were skipped or the run ended before
// it, failed when all its steps failed, the run stopped inside it, or the analysis could not
// analyse it. The analysis is skipped for a run that did not finish.
class PartProgress {
    Q_DECLARE_TR_FUNCTIONS(PartProgress)
public:
    // `committed` are the steps already in the session (a resumed run), counted at once.
    void begin(const Plan &plan, const std::vector<StepOutcome> &committed = {});
    void stepCommitted(const StepOutcome &outcome);
    void progressed(const RunProgress &progress);
    void runEnded(RunState state, const QString &message);
    void analysisStarted();
    void analysisEnded(const std::optional<CampaignResult> &result, const QString &problem);

    const std::vector<PartLine> &lines() const { return lines_; }
    // The line of `key` ("hsfe", "analysis"); null when the plan has no such part.
    const PartLine *line(const QString &key) const;

    static QString statusText(PartStatus status);
    // "12 / 36 steps", with the failed and skipped ones when there are any.
    static QString progressText(const PartLine &line);

private:
    PartLine *partOfStep(int step_index);
    PartLine *mutableLine(const QString &key);
    void settle(PartLine &line);

    std::vector<PartLine> lines_;
    std::vector<QString> step_parts_;  // by step index
};

} // namespace starbench::ui
