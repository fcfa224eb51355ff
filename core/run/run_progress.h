#pragma once

#include "core/run/runner.h"

#include <array>
#include <set>
#include <vector>

namespace starbench {

// Counts steps and captures done of a plan and estimates the bench time still to go:
// from the bench time per capture measured so far for each kind of step, or, before a
// step of that kind has finished, from the plan's instrument (settling, exposures,
// attitude rate).
class ProgressTracker {
public:
    ProgressTracker(const Plan &plan, const std::set<int> &committed_indices);

    // The step at this position of plan.steps is running; `captures` of it are done.
    void setCurrent(std::size_t position, int captures);
    void clearCurrent();
    // The step at `position` is committed: Done with `active_s` of bench time spent on
    // it (pauses excluded) and its captures taken, or skipped / failed (captures 0).
    void stepCommitted(std::size_t position, double active_s, int captures_taken);

    int stepsDone() const { return steps_done_; }
    RunProgress snapshot(RunState state, double bench_elapsed_s, const std::string &message) const;
    // The estimated bench time of one step as planned.
    double estimatedStepS(const PlanStep &step) const;

private:
    const Plan &plan_;
    std::vector<bool> committed_;
    int steps_done_ = 0;
    long long captures_done_ = 0;  // of committed steps (as planned), plus the current one's
    long long current_captures_ = 0;
    std::ptrdiff_t current_ = -1;
    std::array<double, 2> measured_s_{};        // per StepKind
    std::array<long long, 2> measured_captures_{};
};

} // namespace starbench
