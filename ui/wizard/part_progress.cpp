#include "ui/wizard/part_progress.h"

namespace starbench::ui {
namespace {
const QString kAnalysis = QStringLiteral("analysis");
} // namespace

void PartProgress::begin(const Plan &plan, const std::vector<StepOutcome> &committed)
{
    lines_.clear();
    step_parts_.assign(plan.steps.size(), QString());
    for (const PlanStep &step : plan.steps) {
        const QString key = QString::fromStdString(procedureName(step.part));
        PartLine *line = mutableLine(key);
        if (!line) {
            PartLine added;
            added.key = key;
            lines_.push_back(added);
            line = &lines_.back();
        }
        ++line->steps_total;
        if (step.index >= 0 && static_cast<std::size_t>(step.index) < step_parts_.size())
            step_parts_[static_cast<std::size_t>(step.index)] = key;
    }
    PartLine analysis;
    analysis.key = kAnalysis;
    lines_.push_back(analysis);
    for (const StepOutcome &outcome : committed)
        stepCommitted(outcome);
}

PartLine *PartProgress::mutableLine(const QString &key)
{
    for (PartLine &line : lines_)
        if (line.key == key)
            return &line;
    return nullptr;
}

const PartLine *PartProgress::line(const QString &key) const
{
    return const_cast<PartProgress *>(this)->mutableLine(key);
}

PartLine *PartProgress::partOfStep(int step_index)
{
    if (step_index < 0 || static_cast<std::size_t>(step_index) >= step_parts_.size())
        return nullptr;
    return mutableLine(step_parts_[static_cast<std::size_t>(step_index)]);
}

void PartProgress::settle(PartLine &line)
{
    if (line.steps_committed < line.steps_total)
        return;
    const int done = line.steps_committed - line.steps_failed - line.steps_skipped;
    if (done > 0)
        line.status = PartStatus::Done;
    else if (line.steps_failed > 0) {
        line.status = PartStatus::Failed;
        line.detail = tr("every step failed");
    } else {
        line.status = PartStatus::Skipped;
        line.detail = tr("every step was skipped");
    }
}

void PartProgress::stepCommitted(const StepOutcome &outcome)
{
    PartLine *line = partOfStep(outcome.step_index);
    if (!line)
        return;
    ++line->steps_committed;
    if (outcome.status == StepStatus::Failed)
        ++line->steps_failed;
    else if (outcome.status == StepStatus::Skipped)
        ++line->steps_skipped;
    if (line->status == PartStatus::Waiting)
        line->status = PartStatus::Running;
    settle(*line);
}

void PartProgress::progressed(const RunProgress &progress)
{
    if (progress.state == RunState::Finished || progress.state == RunState::Aborted ||
        progress.state == RunState::Failed)
        return;
    PartLine *current = progress.current_step >= 0 ? partOfStep(progress.current_step)
                                                   : mutableLine(QString::fromStdString(procedureName(progress.part)));
    if (current && current->status == PartStatus::Waiting)
        current->status = PartStatus::Running;
}

void PartProgress::runEnded(RunState state, const QString &message)
{
    if (state == RunState::Finished)
        return;
    for (PartLine &line : lines_) {
        if (line.key == kAnalysis) {
            line.status = PartStatus::Skipped;
            line.detail = tr("the run did not finish");
        } else if (line.status == PartStatus::Running) {
            line.status = PartStatus::Failed;
            line.detail = message;
        } else if (line.status == PartStatus::Waiting) {
            line.status = PartStatus::Skipped;
            line.detail = tr("not reached: the run stopped before it");
        }
    }
}

void PartProgress::analysisStarted()
{
    if (PartLine *line = mutableLine(kAnalysis))
        line->status = PartStatus::Running;
}

void PartProgress::analysisEnded(const std::optional<CampaignResult> &result, const QString &problem)
{
    PartLine *analysis = mutableLine(kAnalysis);
    if (!analysis)
        return;
    if (!result) {
        analysis->status = PartStatus::Failed;
        analysis->detail = problem;
        return;
    }
    analysis->status = PartStatus::Done;
    for (const PartFailure &failure : result->not_analysed) {
        PartLine *part = mutableLine(QString::fromStdString(failure.part));
        PartLine &target = part ? *part : *analysis;
        target.status = PartStatus::Failed;
        target.detail = tr("not analysed: %1").arg(QString::fromStdString(failure.reason));
    }
}

QString PartProgress::statusText(PartStatus status)
{
    switch (status) {
    case PartStatus::Waiting: return tr("waiting");
    case PartStatus::Running: return tr("running");
    case PartStatus::Done: return tr("done");
    case PartStatus::Failed: return tr("failed");
    case PartStatus::Skipped: return tr("skipped");
    }
    return {};
}

QString PartProgress::progressText(const PartLine &line)
{
    if (line.steps_total == 0)
        return {};
    QString text = tr("%1 / %2 steps").arg(line.steps_committed).arg(line.steps_total);
    if (line.steps_failed > 0)
        text += tr(", %n failed", nullptr, line.steps_failed);
    if (line.steps_skipped > 0)
        text += tr(", %n skipped", nullptr, line.steps_skipped);
    return text;
}

} // namespace starbench::ui
