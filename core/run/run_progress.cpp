#include "core/run/run_progress.h"

#include <algorithm>

namespace starbench {
namespace {

std::size_t kindSlot(StepKind kind)
{
    return kind == StepKind::AttitudeSeries ? 0 : 1;
}

// The rate of the static-pattern series: the plan's, else the instrument's.
double attitudeRateHz(const Plan &plan)
{
    return plan.parameters.te_static.rate_hz > 0.0 ? plan.parameters.te_static.rate_hz
                                                   : plan.instrument.attitude_rate_hz;
}

} // namespace

ProgressTracker::ProgressTracker(const Plan &plan, const std::set<int> &committed_indices)
    : plan_(plan), committed_(plan.steps.size(), false)
{
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        captures_total_ += step.captures;
        if (committed_indices.count(step.index)) {
            committed_[i] = true;
            ++steps_done_;
            captures_done_ += step.captures;
        } else {
            ++remaining_steps_[kindSlot(step.kind)];
            remaining_captures_[kindSlot(step.kind)] += step.captures;
        }
    }
}

void ProgressTracker::setCurrent(std::size_t position, int captures)
{
    current_ = static_cast<std::ptrdiff_t>(position);
    current_captures_ = captures;
    next_position_ = position;
}

void ProgressTracker::clearCurrent()
{
    current_ = -1;
    current_captures_ = 0;
}

void ProgressTracker::stepCommitted(std::size_t position, double active_s, int captures_taken)
{
    const PlanStep &step = plan_.steps[position];
    if (!committed_[position]) {
        committed_[position] = true;
        ++steps_done_;
        captures_done_ += step.captures;
        --remaining_steps_[kindSlot(step.kind)];
        remaining_captures_[kindSlot(step.kind)] -= step.captures;
    }
    if (captures_taken > 0) {
        measured_s_[kindSlot(step.kind)] += active_s;
        measured_captures_[kindSlot(step.kind)] += captures_taken;
    }
    next_position_ = std::min(position + 1, plan_.steps.empty() ? 0 : plan_.steps.size() - 1);
    clearCurrent();
}

double ProgressTracker::estimatedStepS(const PlanStep &step) const
{
    const std::size_t slot = kindSlot(step.kind);
    if (measured_captures_[slot] > 0)
        return measured_s_[slot] / static_cast<double>(measured_captures_[slot]) * step.captures;
    if (step.kind == StepKind::AttitudeSeries) {
        const double rate_hz = attitudeRateHz(plan_);
        return rate_hz > 0.0 ? step.captures / rate_hz : 0.0;
    }
    // Settling, the acquisition window and the captures; the move itself is not known here.
    return plan_.instrument.settle_s + (step.captures + 1) * plan_.instrument.exposure_ms / 1000.0;
}

double ProgressTracker::remainingS() const
{
    double eta_s = 0.0;
    for (std::size_t slot = 0; slot < 2; ++slot) {
        const auto steps = static_cast<double>(remaining_steps_[slot]);
        const auto captures = static_cast<double>(remaining_captures_[slot]);
        if (measured_captures_[slot] > 0) {
            eta_s += measured_s_[slot] / static_cast<double>(measured_captures_[slot]) * captures;
        } else if (slot == kindSlot(StepKind::AttitudeSeries)) {
            const double rate_hz = attitudeRateHz(plan_);
            eta_s += rate_hz > 0.0 ? captures / rate_hz : 0.0;
        } else {
            eta_s += steps * plan_.instrument.settle_s + (captures + steps) * plan_.instrument.exposure_ms / 1000.0;
        }
    }
    return eta_s;
}

RunProgress ProgressTracker::snapshot(RunState state, double bench_elapsed_s, const std::string &message) const
{
    RunProgress p;
    p.state = state;
    p.steps_done = steps_done_;
    p.steps_total = static_cast<int>(plan_.steps.size());
    p.bench_elapsed_s = bench_elapsed_s;
    p.message = message;
    p.captures_total = captures_total_;
    double eta_s = remainingS();
    if (current_ >= 0) {
        const PlanStep &step = plan_.steps[static_cast<std::size_t>(current_)];
        if (!committed_[static_cast<std::size_t>(current_)] && step.captures > 0)
            eta_s -= estimatedStepS(step) * std::clamp(static_cast<double>(current_captures_) / step.captures, 0.0, 1.0);
        p.current_step = step.index;
    }
    p.captures_done = captures_done_ + current_captures_;
    if (!plan_.steps.empty())
        p.part = plan_.steps[std::min(next_position_, plan_.steps.size() - 1)].part;
    p.eta_s = state == RunState::Running || state == RunState::Paused ? std::max(eta_s, 0.0) : 0.0;
    return p;
}

} // namespace starbench
