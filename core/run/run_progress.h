#pragma once

#include "core/run/runner.h"

#include <array>
#include <set>
#include <vector>

namespace starbench {

// Counts steps and captures done of a plan and estimates the bench time still to go:
// from the bench time per capture measured so far for each kind of step, or, before a
// step of that kind has finished, from the plan's instrument (settling, exposures,
// attitude rate). Every call is O(1) after the constructor: the estimate is kept as sums
// per kind of step, so a plan of 200 000 steps costs no more per step than one of 100.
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
    // `part` is the running step's, else the next one's to run (the last one's at the end).
    RunProgress snapshot(RunState state, double bench_elapsed_s, const std::string &message) const;
    // The estimated bench time of one step as planned.
    double estimatedStepS(const PlanStep &step) const;

private:
    // The estimated bench time of every step not yet committed, from the sums per kind.
    double remainingS() const;

    const Plan &plan_;
    std::vector<bool> committed_;
    int steps_done_ = 0;
    long long captures_total_ = 0;
    long long captures_done_ = 0;  // of committed steps (as planned), plus the current one's
    long long current_captures_ = 0;
    std::ptrdiff_t current_ = -1;
    std::size_t next_position_ = 0;  // where the run goes on: after the last step in hand
    std::array<double, 2> measured_s_{};        // per StepKind
    std::array<long long, 2> measured_captures_{};
    std::array<long long, 2> remaining_steps_{};     // per StepKind, not yet committed
    std::array<long long, 2> remaining_captures_{};  // their planned captures
};

} // namespace starbench
