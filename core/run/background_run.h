#pragma once

#include "core/run/runner.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace starbench {

// Runs a Runner on a thread of its own, so that the thread that starts it (a UI's, a
// command line's) never blocks on the run: it polls isFinished() or waits with
// waitFor(), and pauses, resumes or aborts through control(). The runner's observer is
// called on the run's thread. Destroying a BackgroundRun that is still running aborts the
// run and joins its thread. The Runner must outlive it.
class BackgroundRun {
public:
    explicit BackgroundRun(Runner &runner) : runner_(runner) {}
    ~BackgroundRun();
    BackgroundRun(const BackgroundRun &) = delete;
    BackgroundRun &operator=(const BackgroundRun &) = delete;

    // Starts the run's thread. Throws std::logic_error when already started.
    void start();
    // Waits until the run has ended (returns at once when not started or already joined).
    // Call start(), join() and the destructor from one thread (the owner's).
    void join();
    // Waits up to `timeout` for the run to end; true when it has.
    bool waitFor(std::chrono::milliseconds timeout);
    bool isStarted() const;
    bool isFinished() const;
    // The run's summary. Throws std::logic_error while it has not ended, and rethrows what
    // the run threw (SessionError) when it ended with an exception.
    RunSummary summary() const;
    RunControl &control() { return runner_.control(); }

private:
    Runner &runner_;
    std::thread thread_;
    mutable std::mutex mutex_;
    std::condition_variable finished_changed_;
    bool started_ = false;
    bool finished_ = false;
    RunSummary summary_;
    std::exception_ptr error_;
};

} // namespace starbench
