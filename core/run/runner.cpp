#include "core/run/runner.h"

#include "core/run/run_execution.h"
#include "core/run/run_policy_names.h"

#include <set>
#include <stdexcept>

namespace starbench {
namespace {

void validatePlan(const Plan &plan)
{
    std::set<int> seen;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        const std::string where = "plan step " + std::to_string(i);
        if (step.index < 0)
            throw std::invalid_argument(where + ": index must not be negative, got " + std::to_string(step.index));
        if (!seen.insert(step.index).second)
            throw std::invalid_argument(where + ": index " + std::to_string(step.index) + " appears twice");
        if (step.captures < 1)
            throw std::invalid_argument(where + ": captures must be at least 1, got " + std::to_string(step.captures));
    }
}

} // namespace

Runner::Runner(const Plan &plan, RunDevices devices, Session &session, RunOptions options, RunObserver observer)
    : plan_(plan), devices_(devices), session_(session), options_(std::move(options)), observer_(std::move(observer))
{
    validateRunOptions(options_);
    validatePlan(plan_);
}

RunSummary Runner::run()
{
    RunExecution execution(plan_, devices_, session_, options_, observer_, control_);
    return execution.run();
}

std::string outOfRangePolicyName(OutOfRangePolicy policy)
{
    const std::optional<std::string_view> name = kOutOfRangePolicyNames.findName(policy);
    return name ? std::string(*name) : "unknown";
}

std::string stepFailurePolicyName(StepFailurePolicy policy)
{
    const std::optional<std::string_view> name = kStepFailurePolicyNames.findName(policy);
    return name ? std::string(*name) : "unknown";
}

bool isRunLevelEvent(RunEventKind kind)
{
    switch (kind) {
    case RunEventKind::RunStarted:
    case RunEventKind::RunResumed:
    case RunEventKind::ReplayChecked:
    case RunEventKind::Paused:
    case RunEventKind::Continued:
    case RunEventKind::Held:
    case RunEventKind::ResumedAfterHold:
    case RunEventKind::Aborted:
    case RunEventKind::Stopped:
    case RunEventKind::Finished:
    case RunEventKind::Failed:
        return true;
    case RunEventKind::StepStarted:
    case RunEventKind::StepRetry:
    case RunEventKind::StepDone:
    case RunEventKind::AttemptFailed:
    case RunEventKind::StepSkipped:
    case RunEventKind::StepFailed:
    case RunEventKind::StepInterrupted:
    case RunEventKind::TurntableFaultCleared:
    case RunEventKind::TurntableNotAnswering:
    case RunEventKind::LabOutOfRange:
    case RunEventKind::ChamberSettled:
        return false;
    }
    return false;
}

std::string runStateName(RunState state)
{
    switch (state) {
    case RunState::Running:
        return "running";
    case RunState::Paused:
        return "paused";
    case RunState::Finished:
        return "finished";
    case RunState::Aborted:
        return "aborted";
    case RunState::Failed:
        return "failed";
    case RunState::Held:
        return "held";
    }
    return "unknown";
}

} // namespace starbench
