#include "core/run/run_progress.h"

#include <algorithm>

namespace starbench {
namespace {

std::size_t kindSlot(StepKind kind)
{
    return kind == StepKind::AttitudeSeries ? 0 : 1;
}

} // namespace

ProgressTracker::ProgressTracker(const Plan &plan, const std::set<int> &committed_indices)
    : plan_(plan), committed_(plan.steps.size(), false)
{
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        if (committed_indices.count(plan.steps[i].index)) {
            committed_[i] = true;
            ++steps_done_;
            captures_done_ += plan.steps[i].captures;
        }
    }
}

void ProgressTracker::setCurrent(std::size_t position, int captures)
{
    current_ = static_cast<std::ptrdiff_t>(position);
    current_captures_ = captures;
}

void ProgressTracker::clearCurrent()
{
    current_ = -1;
    current_captures_ = 0;
}

void ProgressTracker::stepCommitted(std::size_t position, double active_s, int captures_taken)
{
    const PlanStep &step = plan_.steps[position];
    committed_[position] = true;
    ++steps_done_;
    captures_done_ += step.captures;
    if (captures_taken > 0) {
        measured_s_[kindSlot(step.kind)] += active_s;
        measured_captures_[kindSlot(step.kind)] += captures_taken;
    }
    clearCurrent();
}

double ProgressTracker::estimatedStepS(const PlanStep &step) const
{
    const std::size_t slot = kindSlot(step.kind);
    if (measured_captures_[slot] > 0)
        return measured_s_[slot] / static_cast<double>(measured_captures_[slot]) * step.captures;
    if (step.kind == StepKind::AttitudeSeries) {
        const double rate_hz = plan_.parameters.te_static.rate_hz > 0.0 ? plan_.parameters.te_static.rate_hz
                                                                        : plan_.instrument.attitude_rate_hz;
        return rate_hz > 0.0 ? step.captures / rate_hz : 0.0;
    }
    // Settling, the acquisition window and the captures; the move itself is not known here.
    return plan_.instrument.settle_s + (step.captures + 1) * plan_.instrument.exposure_ms / 1000.0;
}

RunProgress ProgressTracker::snapshot(RunState state, double bench_elapsed_s, const std::string &message) const
{
    RunProgress p;
    p.state = state;
    p.steps_done = steps_done_;
    p.steps_total = static_cast<int>(plan_.steps.size());
    p.bench_elapsed_s = bench_elapsed_s;
    p.message = message;
    double eta_s = 0.0;
    for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
        const PlanStep &step = plan_.steps[i];
        p.captures_total += step.captures;
        if (committed_[i])
            continue;
        double step_s = estimatedStepS(step);
        if (static_cast<std::ptrdiff_t>(i) == current_ && step.captures > 0)
            step_s *= 1.0 - std::clamp(static_cast<double>(current_captures_) / step.captures, 0.0, 1.0);
        eta_s += step_s;
    }
    p.captures_done = captures_done_ + current_captures_;
    if (current_ >= 0) {
        p.current_step = plan_.steps[static_cast<std::size_t>(current_)].index;
        p.part = plan_.steps[static_cast<std::size_t>(current_)].part;
    } else if (!plan_.steps.empty()) {
        p.part = plan_.steps.front().part;
    }
    p.eta_s = state == RunState::Running || state == RunState::Paused ? eta_s : 0.0;
    return p;
}

} // namespace starbench
