// ProgressTracker keeps its estimate as running sums: it must equal the plain sum over the
// steps still to run, whatever has been committed, measured or is in progress.
#include "core/run/run_progress.h"

#include "run_test_support.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using testing_support::attitudeStep;
using testing_support::planOf;
using testing_support::starStep;

Plan mixedPlan()
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    std::vector<PlanStep> steps;
    steps.push_back(attitudeStep(0, 40));
    steps.push_back(attitudeStep(1, 25));
    for (int i = 2; i < 8; ++i) {
        PlanStep s = starStep(i, 300.0 + 100.0 * i, 900.0, 3 + i, config);
        s.part = i < 5 ? Procedure::TeSingle : Procedure::Hsfe;
        steps.push_back(s);
    }
    Plan plan = planOf(std::move(steps), Procedure::Acceptance);
    plan.instrument.settle_s = 0.7;
    plan.instrument.exposure_ms = 50.0;
    plan.parameters.te_static.rate_hz = 4.0;
    return plan;
}

// The sum the tracker must reproduce, step by step.
double bruteForceEta(const ProgressTracker &tracker, const Plan &plan, const std::set<int> &committed,
                     std::ptrdiff_t current, int current_captures)
{
    double eta = 0.0;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        if (committed.count(plan.steps[i].index))
            continue;
        double s = tracker.estimatedStepS(plan.steps[i]);
        if (static_cast<std::ptrdiff_t>(i) == current)
            s *= 1.0 - static_cast<double>(current_captures) / plan.steps[i].captures;
        eta += s;
    }
    return eta;
}

TEST(ProgressTracker, theRunningEstimateEqualsTheSumOverTheStepsLeft)
{
    const Plan plan = mixedPlan();
    std::set<int> committed{1};  // a resumed run: step 1 was recorded before
    ProgressTracker tracker(plan, committed);
    EXPECT_EQ(tracker.stepsDone(), 1);
    RunProgress p = tracker.snapshot(RunState::Running, 0.0, {});
    // Before anything is measured: 40 samples at 4 Hz, and per star step 0.7 s + (n + 1) x 50 ms.
    double planned = 40.0 / 4.0;
    for (int i = 2; i < 8; ++i)
        planned += 0.7 + (3 + i + 1) * 0.05;
    EXPECT_NEAR(p.eta_s, planned, 1e-9);
    EXPECT_EQ(p.captures_total, 40 + 25 + (5 + 6 + 7 + 8 + 9 + 10));
    EXPECT_EQ(p.captures_done, 25);

    tracker.setCurrent(0, 10);
    EXPECT_NEAR(tracker.snapshot(RunState::Running, 0.0, {}).eta_s, bruteForceEta(tracker, plan, committed, 0, 10), 1e-9);
    tracker.stepCommitted(0, 12.0, 40);  // measured: 0.3 s per attitude sample
    committed.insert(0);
    tracker.setCurrent(2, 2);
    tracker.stepCommitted(2, 6.0, 5);    // 1.2 s per star capture
    committed.insert(2);
    tracker.setCurrent(3, 4);
    p = tracker.snapshot(RunState::Running, 20.0, {});
    EXPECT_NEAR(p.eta_s, bruteForceEta(tracker, plan, committed, 3, 4), 1e-9);
    EXPECT_NEAR(p.eta_s, 1.2 * (6 - 4) + 1.2 * (7 + 8 + 9 + 10), 1e-9);
    EXPECT_EQ(p.captures_done, 25 + 40 + 5 + 4);
    tracker.stepCommitted(3, 0.0, 0);     // skipped: counted as done, nothing measured
    committed.insert(3);
    p = tracker.snapshot(RunState::Running, 25.0, {});
    EXPECT_NEAR(p.eta_s, bruteForceEta(tracker, plan, committed, -1, 0), 1e-9);
    EXPECT_EQ(tracker.snapshot(RunState::Finished, 25.0, {}).eta_s, 0.0);
}

TEST(ProgressTracker, thePartIsTheStepInHandOrTheNextOneNotTheFirstOfThePlan)
{
    const Plan plan = mixedPlan();
    ProgressTracker tracker(plan, {});
    EXPECT_EQ(tracker.snapshot(RunState::Running, 0.0, {}).part, Procedure::TeStatic);
    for (std::size_t i = 0; i < 5; ++i) {
        tracker.setCurrent(i, 0);
        tracker.stepCommitted(i, 1.0, 1);
    }
    // After step 4 (te-single) the run goes on with step 5, the first of HSFE.
    EXPECT_EQ(tracker.snapshot(RunState::Running, 5.0, {}).part, Procedure::Hsfe);
    tracker.setCurrent(3, 0);
    EXPECT_EQ(tracker.snapshot(RunState::Running, 5.0, {}).part, Procedure::TeSingle);
}

} // namespace
} // namespace starbench
