#include "core/run/background_run.h"

#include <stdexcept>

namespace starbench {

BackgroundRun::~BackgroundRun()
{
    if (thread_.joinable()) {
        if (!isFinished())
            runner_.control().requestAbort();
        thread_.join();
    }
}

void BackgroundRun::start()
{
    std::lock_guard lock(mutex_);
    if (started_)
        throw std::logic_error("background run: already started");
    started_ = true;
    thread_ = std::thread([this] {
        RunSummary summary;
        std::exception_ptr error;
        try {
            summary = runner_.run();
        } catch (...) {
            error = std::current_exception();
        }
        std::lock_guard done(mutex_);
        summary_ = summary;
        error_ = error;
        finished_ = true;
        finished_changed_.notify_all();
    });
}

void BackgroundRun::join()
{
    if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id())
        thread_.join();
}

bool BackgroundRun::waitFor(std::chrono::milliseconds timeout)
{
    std::unique_lock lock(mutex_);
    return finished_changed_.wait_for(lock, timeout, [this] { return finished_; });
}

bool BackgroundRun::isStarted() const
{
    std::lock_guard lock(mutex_);
    return started_;
}

bool BackgroundRun::isFinished() const
{
    std::lock_guard lock(mutex_);
    return finished_;
}

RunSummary BackgroundRun::summary() const
{
    std::lock_guard lock(mutex_);
    if (!finished_)
        throw std::logic_error(started_ ? "background run: still running" : "background run: not started");
    if (error_)
        std::rethrow_exception(error_);
    return summary_;
}

} // namespace starbench
