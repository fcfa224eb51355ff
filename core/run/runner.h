#pragma once

#include "core/plan/plan.h"
#include "core/session/session_records.h"
#include "core/session/session_store.h"
#include "core/spots/centroid_estimators.h"
#include "hal/api/clock.h"
#include "hal/api/environment_monitor.h"
#include "hal/api/star_sensor.h"
#include "hal/api/star_simulator.h"
#include "hal/api/turntable.h"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>

namespace starbench {

// The lab conditions a run expects (method: 20 +- 3 degC, 40-80 % RH).
struct LabLimits {
    double temperature_min_c = 17.0;
    double temperature_max_c = 23.0;
    double humidity_min_pct = 40.0;
    double humidity_max_pct = 80.0;
};

enum class OutOfRangePolicy { Warn, Pause };
// What happens to a step that fails (device fault, star lost, spot saturated): retried
// up to RunOptions::max_retries times, then handled by the policy.
enum class StepFailurePolicy { Skip, Pause, Abort };
// What a run does when it cannot go on without a person (a hold): an Operator-class
// turntable fault (emergency stop, limit switch, following error), a device that stays
// unreachable through its retries, or max_consecutive_failed_steps failed steps in a row.
// The step in hand is not committed, so the session can always be resumed.
enum class HoldAction {
    EndRun,  // the run ends with RunState::Held (the command line: exit 5, session open)
    Pause,   // the run pauses with the reason (the window: a dialog); resume tries the step again
};

// The widest acquisition window a run takes, pixels.
inline constexpr int kMaxAcquisitionWindowPx = 4096;

struct RunOptions {
    // Settled: the table's readback stays within this spread over the window.
    double settle_threshold_arcsec = 0.3;
    double settle_window_s = 0.2;
    double settle_poll_hz = 50.0;
    double settle_timeout_s = 10.0;
    double move_timeout_s = 120.0;
    // The settled readback (mean over the settle window) must be this close to the target.
    double position_tolerance_arcsec = 5.0;
    int window_px = 15;              // centroid window side
    int acquisition_window_px = 64;  // the window that first finds the star, window_px..kMaxAcquisitionWindowPx
    double min_snr = 5.0;            // a spot below this counts as lost
    // Centroids of the windowed captures (the acquisition uses the thresholded CoG).
    CentroidEstimator estimator = CentroidEstimator::IterativeWeightedCog;
    LabLimits lab;
    OutOfRangePolicy out_of_range = OutOfRangePolicy::Warn;
    double environment_period_s = 10.0;  // bench-clock interval between environment readings
    int max_retries = 2;
    // Bench-clock wait before the first retry of a step, doubled for each further one, at most
    // retry_backoff_max_s: a device that is coming back gets the time to do so.
    double retry_backoff_s = 0.5;
    double retry_backoff_max_s = 8.0;
    StepFailurePolicy on_failure = StepFailurePolicy::Skip;
    // This many failed steps in a row hold the run instead of being skipped (0: never).
    int max_consecutive_failed_steps = 3;
    // A table that reports moving while its readback and status stay unchanged this long
    // (bench seconds) is frozen: the attempt fails as an unreachable device.
    double frozen_after_s = 3.0;
    bool keep_window_images = false;
    // Resuming on a simulated bench with a virtual clock: drive the committed steps again,
    // without recording them, so that the simulator reaches the state it had when the run
    // stopped and the rest of the run comes out as an uninterrupted run would; the replayed
    // captures are compared with the recorded ones. Not stored in the session: it is decided
    // when a run is resumed, and only makes sense on a deterministic bench.
    bool replay_committed_steps = false;
    // Not stored either: the command line ends a held run, the window pauses it.
    HoldAction on_hold = HoldAction::EndRun;
};

// The devices a run drives, and the bench's clock.
struct RunDevices {
    hal::Turntable &turntable;
    hal::StarSimulator &star_simulator;
    hal::StarSensor &star_sensor;
    hal::EnvironmentMonitor &environment;
    hal::Clock &clock;
};

// Held: stopped for a person (see HoldAction); the session stays open and resumable.
enum class RunState { Running, Paused, Finished, Aborted, Failed, Held };

struct RunProgress {
    RunState state = RunState::Running;
    Procedure part = Procedure::TeSingle;
    int current_step = -1;
    int steps_done = 0;              // committed (including skipped), resumed ones included
    int steps_total = 0;
    long long captures_done = 0;
    long long captures_total = 0;
    double bench_elapsed_s = 0.0;    // bench clock since the run started
    double eta_s = 0.0;              // bench-clock time still to go, estimated
    std::string message;             // why it paused, failed or aborted
    bool held = false;               // paused for a person (HoldAction::Pause): clear the cause, then resume
};

// Pause, resume and abort, from any thread (the UI's), while run() works on another.
class RunControl {
public:
    void requestPause();
    void resume();
    void requestAbort();
    bool abortRequested() const { return abort_.load(); }
    bool pauseRequested() const { return pause_.load(); }
    // Called by the runner between steps: blocks while paused; returns false on abort.
    bool waitWhilePaused();

private:
    std::atomic<bool> pause_{false};
    std::atomic<bool> abort_{false};
    std::mutex mutex_;
    std::condition_variable changed_;
};

// What a runner event reports. Consumers decide by the kind; the text is for people and
// may change.
enum class RunEventKind {
    // The run as a whole, written to the session at once.
    RunStarted,        // a run of a new session started
    RunResumed,        // a run of a session with committed steps started again
    ReplayChecked,     // committed steps were driven again and compared with the recording
    Paused,            // by the operator or a policy (RunProgress::message says why)
    Continued,         // after a pause
    Held,              // stopped for a person (HoldAction)
    ResumedAfterHold,  // a person cleared the cause of a hold and resumed
    Aborted,           // by the operator; the table is stopped
    Stopped,           // a failed step stopped the run (StepFailurePolicy::Abort)
    Finished,          // every step is committed
    Failed,            // something unexpected ended the run
    // One step, recorded with the step's records.
    StepStarted,       // an attempt started
    StepRetry,         // an attempt is tried again after a failed one
    StepDone,
    AttemptFailed,
    StepSkipped,       // failed every attempt; skipped by the policy
    StepFailed,        // failed every attempt; the run stops or pauses by the policy
    StepInterrupted,   // the abort came in the middle of the step: not committed
    TurntableFaultCleared,   // a transient table fault cleared before a retry
    TurntableNotAnswering,   // the table did not answer before a retry
    LabOutOfRange,     // the lab's temperature or humidity is out of its limits
    ChamberSettled,    // a thermal plateau's setpoint was reached and the sensor settled
};

// True for the kinds about the run as a whole (RunStarted .. Failed).
bool isRunLevelEvent(RunEventKind kind);

// One event of a run: its kind and the record the session keeps.
struct RunEvent {
    RunEventKind kind = RunEventKind::RunStarted;
    EventRecord record;
    int step_index = -1;  // the plan step in hand when it happened; -1 between steps
};

// Called on the runner's thread; keep them short (post to the UI thread, print a line).
struct RunObserver {
    std::function<void(const RunProgress &)> progress;
    std::function<void(const StepRecords &)> step_committed;
    std::function<void(const RunEvent &)> event;
};

struct RunSummary {
    RunState state = RunState::Finished;  // Finished, Aborted, Failed or Held
    int steps_done = 0;
    int steps_skipped = 0;
    int steps_failed = 0;
    double bench_duration_s = 0.0;
    std::string message;
};

// Runs a plan's steps on a bench into a session: for each step not yet committed,
// move -> wait until settled -> capture -> centroid -> commit, with the lab monitored.
// Steps already in the session (a resumed run) are not repeated. Device faults and lost
// stars are recorded and handled by the failure policy; an abort stops the table safely.
// Throws SessionError only when the session cannot record; never from a device fault.
// Call from a worker thread (BackgroundRun does); control() may be used from any thread
// meanwhile. The order of a step, the settle criterion and the policies: docs/RUNNER.md.
class Runner {
public:
    // Throws std::invalid_argument for bad options (validateRunOptions) or a plan whose
    // step indices are not unique and non-negative or whose steps have no captures.
    Runner(const Plan &plan, RunDevices devices, Session &session, RunOptions options = {},
           RunObserver observer = {});
    RunSummary run();
    RunControl &control() { return control_; }

private:
    const Plan plan_;  // a copy: a plan built in the call that makes the Runner stays valid
    RunDevices devices_;
    Session &session_;
    RunOptions options_;
    RunObserver observer_;
    RunControl control_;
};

// Throws std::invalid_argument naming the first field that is NaN or out of range.
void validateRunOptions(const RunOptions &options);

// The options as JSON ("schema": "starbench.run-options", "version": 1), and back.
// runOptionsFromJson takes missing fields from the defaults and throws
// std::invalid_argument naming the field that is unknown, of the wrong type or out of range.
std::string runOptionsToJson(const RunOptions &options);
// Throws std::invalid_argument naming the field.
RunOptions runOptionsFromJson(const std::string &json);

// "warn", "pause"; "skip", "pause", "abort"; "running", "paused", "finished", "aborted",
// "failed", "held".
std::string outOfRangePolicyName(OutOfRangePolicy policy);
std::string stepFailurePolicyName(StepFailurePolicy policy);
std::string runStateName(RunState state);

} // namespace starbench
