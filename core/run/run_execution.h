#pragma once

#include "core/run/run_progress.h"
#include "core/run/runner.h"
#include "core/run/settle.h"

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace starbench {

// One run of a Runner: the loop over the plan's steps, the retries and policies, the
// checkpoints (lab conditions, pause, abort) between captures and steps, the events and
// the progress. The step bodies (run_steps.cpp) throw hal::DeviceFault or StepFailure for
// a failed attempt and RunAborted when an abort is seen; nothing else is caught here but
// at run() itself. Internal to core/run.
class RunExecution {
public:
    RunExecution(const Plan &plan, RunDevices devices, Session &session, const RunOptions &options,
                 const RunObserver &observer, RunControl &control);
    RunSummary run();

    // An attempt of a step failed for a reason of the measurement (not a device fault).
    class StepFailure : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };
    // An abort was requested; unwinds the step without committing it.
    struct RunAborted {};

private:
    enum class StepEnd { Committed, Aborted, StopRun, Held };
    // Why the last attempt failed, and what that says about going on.
    struct AttemptFailure {
        std::string reason;
        bool unreachable = false;  // a device did not answer: waiting may help, skipping does not
    };

    StepEnd runStep(std::size_t position);
    // One attempt: fills records.captures / attitudes and the outcome's readback.
    void attempt(const PlanStep &step, StepRecords &records);
    void starCaptures(const PlanStep &step, StepRecords &records);
    // A rate step (rate_sweep.cpp): the sweep at constant rate, windows following the star.
    void rateSweep(const PlanStep &step, StepRecords &records);
    // A thermal step (run_thermal_step.cpp): the chamber to the step's setpoint and, on the
    // first step of a plateau in this run, the wait for the sensor's temperature to settle.
    // Throws StepFailure when it does not settle within the plan's timeout.
    void bringChamberTo(const PlanStep &step);
    // The star simulator at a sensitivity step's magnitude; for a star step without one
    // after such steps (the parts an acceptance run includes after the ladder), back at the
    // magnitude it had before the first of them.
    void setStarMagnitudeFor(const PlanStep &step);
    // The table's readback and the bench time it was taken at; not valid when the table
    // cannot answer.
    struct TimedReadback {
        hal::TurntablePosition position;
        double time_s = 0.0;
        bool valid = false;
    };
    TimedReadback readbackNow();
    // The readback at the mid-exposure time of capture or sample k, between readbacks[k] and
    // readbacks[k + 1] (taken before and after it); NaN when neither is valid.
    static hal::TurntablePosition readbackAt(double time_s, const std::vector<TimedReadback> &readbacks, std::size_t k);
    // The position the table latched on the exposure centred at `exposure_mid_s`, where it
    // latches on the sensor's exposures; nullopt otherwise (the readbacks are interpolated).
    std::optional<hal::TurntablePosition> latchedAt(double exposure_mid_s);
    void attitudeSeries(const PlanStep &step, StepRecords &records);
    // Moves, waits until stopped and settled; returns the settled readback. Throws
    // StepFailure when the table does not stop, settle or reach the target.
    hal::TurntablePosition moveAndSettle(const hal::TurntablePosition &target);
    // Clears a latched table fault only when the table marks it Transient and is at rest.
    void recoverBeforeRetry();
    // The wait before retry `retry` (1, 2, ...): retry_backoff_s doubled per retry, capped;
    // in slices, so an abort is seen within a slice. Throws RunAborted.
    void backOffBeforeRetry(int retry);
    // An Operator-class table fault that no software may clear, as the hold's reason; or
    // nothing. A table that cannot be asked counts as unreachable (`unreachable` set).
    std::optional<std::string> operatorFault(bool &unreachable);
    // Ends or pauses the run for a person (RunOptions::on_hold); the step is not committed.
    // Returns Held when the run ends; returns nothing when it was resumed (the step is tried
    // again). Throws RunAborted for an abort while paused.
    std::optional<StepEnd> hold(const std::string &reason);
    // Stops the table and waits until it is at rest, at most move_timeout_s and no longer
    // than frozen_after_s of an unchanging readback; returns what went wrong, or nothing.
    std::string stopTableSafely();
    // Watches a table that reports moving for a frozen readback and status.
    struct FreezeWatch {
        hal::TurntableStatus last;
        double changed_s = 0.0;
        bool started = false;
    };
    // Throws an Unreachable DeviceFault when the table has been frozen for frozen_after_s.
    void checkNotFrozen(FreezeWatch &watch, const std::string &while_doing);
    void commit(std::size_t position, StepRecords &records, double active_s, int captures_taken);
    // Writes what the active step gathered (events, readings) when it will not be committed.
    void flushActive();

    // Between captures and steps: a due lab reading, then a requested pause or abort.
    // Throws RunAborted.
    void checkpoint();
    void readEnvironmentIfDue();
    // A reading now, due or not: a thermal step's captures are bracketed by two, which the
    // analysis takes the step's temperature from.
    void readEnvironment();
    // The star sensor's temperature, or where it reports none (NaN), the environment
    // device's probe on it (NaN without one).
    double unitTemperatureC(const hal::EnvironmentReading &reading) const;
    void pauseHere();
    void captureTaken();

    // An event of the active step goes with its records; a run-level one is written at once.
    void event(RunEventKind kind, EventLevel level, const std::string &text);
    void reportProgress(RunState state, const std::string &message = {});
    double benchNowS() const { return devices_.clock.nowS(); }
    double elapsedS() const { return benchNowS() - start_s_; }
    std::string stepName(const PlanStep &step) const;
    void replayCommittedStep(std::size_t position);
    bool matchesRecorded(const StepRecords &records) const;

    const Plan &plan_;
    RunDevices devices_;
    Session &session_;
    const RunOptions &options_;
    const RunObserver &observer_;
    RunControl &control_;

    std::set<int> committed_;
    ProgressTracker progress_;
    StepRecords *active_ = nullptr;
    std::size_t active_position_ = 0;
    int active_captures_ = 0;
    double start_s_ = 0.0;
    double last_environment_s_ = 0.0;
    bool environment_read_ = false;
    double paused_s_ = 0.0;          // bench time spent paused, for the per-capture rate
    double last_progress_s_ = 0.0;
    std::string pause_reason_;       // set when the run pauses itself
    int consecutive_failed_steps_ = 0;
    int settled_plateau_ = -1;       // the thermal plateau settled in this run, -1 for none
    // The simulator's magnitude before this run's first sensitivity step; none before one.
    std::optional<double> magnitude_before_ladder_;
    bool held_ = false;              // paused for a person, until resumed
    RunSummary summary_;
    // Replaying a committed step: the devices are driven exactly as when it was recorded,
    // nothing is written, and the captures are compared with the recorded ones.
    bool replaying_ = false;
    int replayed_steps_ = 0;
    int replay_mismatches_ = 0;
    mutable std::optional<std::map<int, std::vector<AttitudeRecord>>> recorded_attitudes_;  // by step
};

} // namespace starbench
