#include "core/run/run_execution.h"

#include "core/run/lab_conditions.h"
#include "core/units/utc_time.h"
#include "hal/api/device_fault.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace starbench {
namespace {

// Progress within a step at most this often, in bench seconds.
constexpr double kProgressPeriodS = 1.0;

std::set<int> committedSet(const Session &session)
{
    const std::vector<int> indices = session.committedStepIndices();
    return {indices.begin(), indices.end()};
}

std::chrono::milliseconds millisecondsOf(double seconds)
{
    return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

} // namespace

RunExecution::RunExecution(const Plan &plan, RunDevices devices, Session &session, const RunOptions &options,
                           const RunObserver &observer, RunControl &control)
    : plan_(plan), devices_(devices), session_(session), options_(options), observer_(observer), control_(control),
      committed_(committedSet(session)), progress_(plan, committed_)
{
}

std::string RunExecution::stepName(const PlanStep &step) const
{
    return "step " + std::to_string(step.index) + " (" + procedureName(step.part) + ", "
           + (step.kind == StepKind::StarCaptures ? "star captures" : "attitude series") + ")";
}

RunSummary RunExecution::run()
{
    start_s_ = benchNowS();
    last_progress_s_ = start_s_;
    for (const StepOutcome &outcome : session_.steps()) {
        if (!committed_.count(outcome.step_index))
            continue;
        summary_.steps_done += outcome.status == StepStatus::Done ? 1 : 0;
        summary_.steps_skipped += outcome.status == StepStatus::Skipped ? 1 : 0;
        summary_.steps_failed += outcome.status == StepStatus::Failed ? 1 : 0;
    }
    const int total = static_cast<int>(plan_.steps.size());
    const int already = progress_.stepsDone();
    event(already == 0 ? RunEventKind::RunStarted : RunEventKind::RunResumed, EventLevel::Info,
          already == 0 ? "run started: " + std::to_string(total) + " steps of " + procedureName(plan_.parameters.procedure)
                       : "run resumed: " + std::to_string(already) + " of " + std::to_string(total)
                             + " steps already committed");
    reportProgress(RunState::Running);

    try {
        for (std::size_t position = 0; position < plan_.steps.size(); ++position) {
            if (committed_.count(plan_.steps[position].index)) {
                if (options_.replay_committed_steps)
                    replayCommittedStep(position);
                continue;
            }
            if (replayed_steps_ > 0) {
                event(RunEventKind::ReplayChecked, replay_mismatches_ == 0 ? EventLevel::Info : EventLevel::Warning,
                      "replayed " + std::to_string(replayed_steps_) + " committed steps on the bench: "
                          + (replay_mismatches_ == 0 ? "every capture reproduced as recorded"
                                                     : std::to_string(replay_mismatches_)
                                                           + " steps differ from the recording"));
                replayed_steps_ = 0;
            }
            const StepEnd end = runStep(position);
            if (end == StepEnd::Aborted) {
                const std::string problem = stopTableSafely();
                summary_.state = RunState::Aborted;
                summary_.message = problem.empty() ? "aborted by the operator; the turntable is stopped"
                                                   : "aborted by the operator; " + problem;
                event(RunEventKind::Aborted, problem.empty() ? EventLevel::Warning : EventLevel::Error, "run " + summary_.message);
                break;
            }
            if (end == StepEnd::Held) {
                const std::string problem = stopTableSafely();
                if (!problem.empty())
                    summary_.message += "; " + problem;
                event(RunEventKind::Held, EventLevel::Error,
                      "run held: " + summary_.message + "; the session stays open for a person to clear the cause and resume it");
                break;
            }
            if (end == StepEnd::StopRun) {
                const std::string problem = stopTableSafely();
                summary_.state = RunState::Failed;
                if (!problem.empty())
                    summary_.message += "; " + problem;
                event(RunEventKind::Stopped, EventLevel::Error, "run stopped: " + summary_.message);
                break;
            }
        }
        if (summary_.state == RunState::Finished) {
            summary_.message = std::to_string(summary_.steps_done) + " steps done, "
                               + std::to_string(summary_.steps_skipped) + " skipped, "
                               + std::to_string(summary_.steps_failed) + " failed";
            event(RunEventKind::Finished, EventLevel::Info, "run finished: " + summary_.message);
        }
    } catch (const SessionError &) {
        // Nothing more can be recorded: leave the table at rest and report the session's error.
        active_ = nullptr;
        stopTableSafely();
        throw;
    } catch (const std::exception &e) {
        active_ = nullptr;
        const std::string problem = stopTableSafely();
        summary_.state = RunState::Failed;
        summary_.message = std::string("run failed: ") + e.what() + (problem.empty() ? "" : "; " + problem);
        event(RunEventKind::Failed, EventLevel::Error, summary_.message);
    }
    summary_.bench_duration_s = elapsedS();
    reportProgress(summary_.state, summary_.message);
    return summary_;
}

RunExecution::StepEnd RunExecution::runStep(std::size_t position)
{
    const PlanStep &step = plan_.steps[position];
    const std::string name = stepName(step);
    StepRecords records;
    records.outcome.step_index = step.index;
    records.outcome.started_s = benchNowS();
    active_ = &records;
    active_position_ = position;
    active_captures_ = 0;
    progress_.setCurrent(position, 0);
    const int budget = options_.max_retries + 1;
    int attempts = 0;
    AttemptFailure failure;
    try {
        for (;;) {
            std::optional<std::string> operator_fault;
            for (int a = 1; a <= budget && !operator_fault; ++a) {
                ++attempts;
                records.captures.clear();
                records.attitudes.clear();
                active_captures_ = 0;
                progress_.setCurrent(position, 0);
                const double attempt_start_s = benchNowS();
                const double paused_before_s = paused_s_;
                try {
                    checkpoint();  // a due lab reading, a pause or an abort before anything moves
                    if (a > 1) {
                        event(RunEventKind::StepRetry, EventLevel::Info, name + ": retry " + std::to_string(a - 1) + " of "
                                                    + std::to_string(options_.max_retries) + " after: " + failure.reason);
                        backOffBeforeRetry(a - 1);
                        recoverBeforeRetry();
                    }
                    event(RunEventKind::StepStarted, EventLevel::Info, name + " started (attempt " + std::to_string(a) + " of "
                                                + std::to_string(budget) + ")");
                    attempt(step, records);
                    const double active_s = benchNowS() - attempt_start_s - (paused_s_ - paused_before_s);
                    records.outcome.status = StepStatus::Done;
                    records.outcome.attempts = attempts;
                    records.outcome.reason = failure.reason.empty() ? "" : "retried after: " + failure.reason;
                    const int taken = static_cast<int>(records.captures.size() + records.attitudes.size());
                    event(RunEventKind::StepDone, EventLevel::Info, name + " done: " + std::to_string(taken) + " captures");
                    consecutive_failed_steps_ = 0;
                    commit(position, records, active_s, taken);
                    return StepEnd::Committed;
                } catch (const hal::DeviceFault &e) {
                    failure = {std::string("device fault: ") + e.what(), e.unreachable()};
                } catch (const StepFailure &e) {
                    failure = {e.what(), false};
                }
                event(RunEventKind::AttemptFailed, EventLevel::Warning, name + " attempt " + std::to_string(a) + " of " + std::to_string(budget)
                                               + " failed: " + failure.reason);
                bool table_unreachable = false;
                operator_fault = operatorFault(table_unreachable);
                failure.unreachable = failure.unreachable || table_unreachable;
            }

            // A replay drives recorded steps again: it ends them as they were recorded.
            std::string hold_reason;
            if (operator_fault)
                hold_reason = name + ": " + *operator_fault;
            else if (failure.unreachable)
                hold_reason = name + ": a device is not answering after " + std::to_string(attempts)
                              + " attempts: " + failure.reason;
            else if (options_.on_failure == StepFailurePolicy::Skip && options_.max_consecutive_failed_steps > 0
                     && consecutive_failed_steps_ + 1 >= options_.max_consecutive_failed_steps)
                hold_reason = std::to_string(consecutive_failed_steps_ + 1) + " steps in a row failed; the last, "
                              + name + ", after " + std::to_string(attempts) + " attempts: " + failure.reason;
            if (!hold_reason.empty() && !replaying_) {
                records.captures.clear();
                records.attitudes.clear();
                if (const std::optional<StepEnd> end = hold(hold_reason))
                    return *end;
                consecutive_failed_steps_ = 0;
                attempts = 0;
                continue;  // resumed by a person: the step gets its attempts again
            }

            records.captures.clear();
            records.attitudes.clear();
            records.outcome.attempts = attempts;
            records.outcome.reason = failure.reason;
            const std::string failed =
                name + " failed after " + std::to_string(attempts) + " attempts: " + failure.reason;
            switch (options_.on_failure) {
            case StepFailurePolicy::Skip:
                records.outcome.status = StepStatus::Skipped;
                event(RunEventKind::StepSkipped, EventLevel::Warning,
                      name + " skipped after " + std::to_string(attempts) + " attempts: " + failure.reason);
                ++consecutive_failed_steps_;
                commit(position, records, 0.0, 0);
                return StepEnd::Committed;
            case StepFailurePolicy::Abort:
                records.outcome.status = StepStatus::Failed;
                event(RunEventKind::StepFailed, EventLevel::Error, failed + "; the run stops");
                commit(position, records, 0.0, 0);
                summary_.message = failed;
                return StepEnd::StopRun;
            case StepFailurePolicy::Pause:
                event(RunEventKind::StepFailed, EventLevel::Warning, failed + "; pausing");
                // The step is not committed while the run waits: keep what it recorded.
                flushActive();
                pause_reason_ = failed + "; resume to try it again";
                control_.requestPause();
                pauseHere();
                break;
            }
        }
    } catch (const RunAborted &) {
        event(RunEventKind::StepInterrupted, EventLevel::Warning, name + " interrupted by the abort: not committed");
        flushActive();
        active_ = nullptr;
        progress_.clearCurrent();
        return StepEnd::Aborted;
    }
}

std::optional<RunExecution::StepEnd> RunExecution::hold(const std::string &reason)
{
    flushActive();
    if (options_.on_hold == HoldAction::Pause) {
        event(RunEventKind::Held, EventLevel::Error, "run held: " + reason);
        pause_reason_ = reason + "; a person clears the cause, then resumes";
        control_.requestPause();
        held_ = true;
        try {
            pauseHere();
        } catch (const RunAborted &) {
            held_ = false;
            throw;
        }
        held_ = false;
        event(RunEventKind::ResumedAfterHold, EventLevel::Info, "resumed by a person after: " + reason);
        return std::nullopt;
    }
    active_ = nullptr;
    progress_.clearCurrent();
    summary_.state = RunState::Held;
    summary_.message = reason;
    return StepEnd::Held;
}

std::optional<std::string> RunExecution::operatorFault(bool &unreachable)
{
    hal::TurntableStatus status;
    try {
        status = devices_.turntable.status();
    } catch (const hal::DeviceFault &e) {
        unreachable = unreachable || e.unreachable();
        return std::nullopt;
    }
    if (status.faulted && status.fault_class == hal::FaultClass::Unresponsive)
        unreachable = true;
    if (!status.needsAPerson())
        return std::nullopt;
    return "the turntable reports \"" + status.fault_text + "\", which only a person may clear";
}

void RunExecution::backOffBeforeRetry(int retry)
{
    const double wait_s =
        std::min(options_.retry_backoff_s * std::pow(2.0, std::max(retry - 1, 0)), options_.retry_backoff_max_s);
    if (wait_s <= 0.0)
        return;
    const double until_s = benchNowS() + wait_s;
    for (double left_s = wait_s; left_s > 0.0; left_s = until_s - benchNowS()) {
        if (control_.abortRequested())
            throw RunAborted{};
        devices_.clock.sleepFor(std::min(left_s, 0.25));
    }
}

void RunExecution::attempt(const PlanStep &step, StepRecords &records)
{
    if (step.kind == StepKind::StarCaptures)
        starCaptures(step, records);
    else
        attitudeSeries(step, records);
}

void RunExecution::replayCommittedStep(std::size_t position)
{
    replaying_ = true;
    try {
        runStep(position);
    } catch (...) {
        replaying_ = false;
        throw;
    }
    replaying_ = false;
}

bool RunExecution::matchesRecorded(const StepRecords &records) const
{
    const std::vector<CaptureRecord> recorded = session_.captures(records.outcome.step_index);
    if (recorded.size() != records.captures.size())
        return false;
    for (std::size_t i = 0; i < recorded.size(); ++i) {
        const CaptureRecord &a = recorded[i];
        const CaptureRecord &b = records.captures[i];
        const bool same_x = a.x_px == b.x_px || (std::isnan(a.x_px) && std::isnan(b.x_px));
        const bool same_y = a.y_px == b.y_px || (std::isnan(a.y_px) && std::isnan(b.y_px));
        if (!same_x || !same_y || a.timestamp_s != b.timestamp_s)
            return false;
    }
    if (!recorded_attitudes_) {
        // Read once for the whole replay: reading them all again for every replayed step
        // made a resume cost O(steps x samples).
        recorded_attitudes_.emplace();
        for (AttitudeRecord &a : session_.attitudes())
            (*recorded_attitudes_)[a.step_index].push_back(std::move(a));
    }
    const auto found = recorded_attitudes_->find(records.outcome.step_index);
    const std::size_t recorded_count = found == recorded_attitudes_->end() ? 0 : found->second.size();
    if (recorded_count != records.attitudes.size())
        return false;
    for (std::size_t i = 0; i < recorded_count; ++i)
        if (found->second[i].q_wxyz != records.attitudes[i].q_wxyz)
            return false;
    return true;
}

void RunExecution::commit(std::size_t position, StepRecords &records, double active_s, int captures_taken)
{
    records.outcome.finished_s = benchNowS();
    active_ = nullptr;
    if (replaying_) {
        ++replayed_steps_;
        if (!matchesRecorded(records))
            ++replay_mismatches_;
        return;
    }
    session_.commitStep(records);
    committed_.insert(records.outcome.step_index);
    progress_.stepCommitted(position, active_s, captures_taken);
    summary_.steps_done += records.outcome.status == StepStatus::Done ? 1 : 0;
    summary_.steps_skipped += records.outcome.status == StepStatus::Skipped ? 1 : 0;
    summary_.steps_failed += records.outcome.status == StepStatus::Failed ? 1 : 0;
    if (observer_.step_committed)
        observer_.step_committed(records);
    reportProgress(RunState::Running);
}

void RunExecution::flushActive()
{
    if (!active_ || replaying_)
        return;
    if (!active_->events.empty())
        session_.appendEvents(active_->events);
    if (!active_->environment.empty())
        session_.appendEnvironment(active_->environment);
    active_->events.clear();
    active_->environment.clear();
}

std::string RunExecution::stopTableSafely()
{
    try {
        devices_.turntable.stop();
        FreezeWatch watch;
        const double deadline_s = benchNowS() + options_.move_timeout_s;
        for (;;) {
            const double remaining_s = deadline_s - benchNowS();
            if (remaining_s <= 0.0)
                return "the turntable did not stop within " + fixedText(options_.move_timeout_s, 1) + " s";
            if (devices_.turntable.waitUntilStopped(millisecondsOf(std::min(remaining_s, 0.25))))
                return {};
            checkNotFrozen(watch, "the stop");
        }
    } catch (const hal::DeviceFault &e) {
        return std::string("could not stop the turntable: ") + e.what();
    }
}

void RunExecution::checkNotFrozen(FreezeWatch &watch, const std::string &while_doing)
{
    const hal::TurntableStatus s = devices_.turntable.status();
    const double now_s = benchNowS();
    const bool unchanged = watch.started && s.moving == watch.last.moving && s.faulted == watch.last.faulted
                           && s.position.rotation_deg == watch.last.position.rotation_deg
                           && s.position.tilt_deg == watch.last.position.tilt_deg;
    if (!unchanged) {
        watch = {s, now_s, true};
        return;
    }
    if (s.moving && now_s - watch.changed_s >= options_.frozen_after_s)
        throw hal::DeviceFault("turntable frozen during " + while_doing
                                   + ": it reports moving, but its readback and status have not changed for "
                                   + fixedText(now_s - watch.changed_s, 1) + " s",
                               hal::DeviceFaultKind::Unreachable);
}

void RunExecution::checkpoint()
{
    readEnvironmentIfDue();
    if (control_.abortRequested())
        throw RunAborted{};
    if (control_.pauseRequested())
        pauseHere();
}

void RunExecution::readEnvironmentIfDue()
{
    const double now_s = benchNowS();
    if (environment_read_ && now_s - last_environment_s_ < options_.environment_period_s)
        return;
    readEnvironment();
}

void RunExecution::readEnvironment()
{
    environment_read_ = true;
    last_environment_s_ = benchNowS();
    const hal::EnvironmentReading reading = devices_.environment.read();
    LabLimits limits = options_.lab;
    if (active_position_ < plan_.steps.size() && plan_.steps[active_position_].part == Procedure::Thermal) {
        // The thermal part sets the chamber's temperature itself: during its steps only the
        // humidity (and an unreadable temperature) is judged against the lab's limits. The
        // other parts of the plan (an acceptance run's) are judged in full, those after it
        // in the chamber where its profile left it.
        limits.temperature_min_c = -std::numeric_limits<double>::infinity();
        limits.temperature_max_c = std::numeric_limits<double>::infinity();
    }
    const EnvironmentRecord record = environmentRecordOf(reading, unitTemperatureC(reading), limits);
    if (active_)
        active_->environment.push_back(record);
    else if (!replaying_)
        session_.appendEnvironment({record});
    if (record.in_range)
        return;
    const std::string text = "lab conditions out of range: " + outOfRangeText(record, limits);
    event(RunEventKind::LabOutOfRange, EventLevel::Warning, text);
    if (options_.out_of_range == OutOfRangePolicy::Pause) {
        pause_reason_ = text;
        control_.requestPause();
    }
}

double RunExecution::unitTemperatureC(const hal::EnvironmentReading &reading) const
{
    const double sensor_c = devices_.star_sensor.temperatureC();
    return std::isfinite(sensor_c) ? sensor_c : reading.sensor_temperature_c;
}

void RunExecution::pauseHere()
{
    const std::string message = pause_reason_.empty() ? "paused by the operator" : pause_reason_;
    pause_reason_.clear();
    event(RunEventKind::Paused, EventLevel::Info, "run paused: " + message);
    reportProgress(RunState::Paused, message);
    const double since_s = benchNowS();
    const bool go_on = control_.waitWhilePaused();
    paused_s_ += benchNowS() - since_s;
    if (!go_on)
        throw RunAborted{};
    event(RunEventKind::Continued, EventLevel::Info, "run resumed");
    reportProgress(RunState::Running);
}

void RunExecution::captureTaken()
{
    ++active_captures_;
    progress_.setCurrent(active_position_, active_captures_);
    if (benchNowS() - last_progress_s_ >= kProgressPeriodS)
        reportProgress(RunState::Running);
}

void RunExecution::event(RunEventKind kind, EventLevel level, const std::string &text)
{
    EventRecord record;
    record.timestamp_s = benchNowS();
    record.utc = utcNow(UtcPrecision::Milliseconds);
    record.level = level;
    record.text = text;
    if (replaying_)
        return;  // recorded when the step first ran
    if (active_ && !isRunLevelEvent(kind))
        active_->events.push_back(record);
    else
        session_.appendEvents({record});
    if (observer_.event)
        observer_.event(RunEvent{kind, record, active_ ? plan_.steps[active_position_].index : -1});
}

void RunExecution::reportProgress(RunState state, const std::string &message)
{
    last_progress_s_ = benchNowS();
    if (!observer_.progress)
        return;
    RunProgress p = progress_.snapshot(state, elapsedS(), message);
    p.held = held_ && state == RunState::Paused;
    observer_.progress(p);
}

} // namespace starbench
