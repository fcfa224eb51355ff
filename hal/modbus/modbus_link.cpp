#include "hal/modbus/modbus_link.h"

#include "hal/api/device_fault.h"

#include <algorithm>
#include <limits>

namespace starbench::hal::modbus {

using Clock = std::chrono::steady_clock;

std::string linkStateName(LinkState state)
{
    switch (state) {
    case LinkState::Connected: return "connected";
    case LinkState::Degraded: return "degraded";
    case LinkState::Lost: return "lost";
    }
    return "?";
}

struct ModbusLink::Job {
    std::string what;
    Action action;
    Retry retry;
    bool done = false;
    bool abandoned = false;
    std::string error;  // empty: it succeeded
    DeviceFaultKind error_kind = DeviceFaultKind::Failed;
};

namespace {
const LinkConfig &validated(const LinkConfig &config, const std::string &device_name)
{
    config.validate(device_name + " link");
    return config;
}
} // namespace

ModbusLink::ModbusLink(LinkConfig config, std::string device_name)
    : config_(validated(config, device_name)), description_(device_name + " (" + config_.describe() + ")"),
      transport_(config_), reconnect_backoff_(config_.reconnect_backoff_min)
{
}

ModbusLink::~ModbusLink() { close(); }

void ModbusLink::close()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable())
        thread_.join();
    std::lock_guard lock(mutex_);
    for (const auto &job : jobs_) {
        job->error = description_ + ": " + job->what + ": the link was closed";
        job->error_kind = DeviceFaultKind::Unreachable;
        job->done = true;
    }
    progress_.notify_all();
}

void ModbusLink::setListener(std::function<void()> listener) { listener_ = std::move(listener); }

void ModbusLink::open(Action poll)
{
    poll_ = std::move(poll);
    next_poll_ = Clock::now();
    thread_ = std::thread([this] { run(); });
    std::unique_lock lock(mutex_);
    progress_.wait_for(lock, config_.effectiveCommandTimeout(), [&] { return first_poll_done_; });
    if (state_ == LinkState::Connected && poll_refusal_.empty())
        return;
    const std::string why = !poll_refusal_.empty() ? poll_refusal_
                            : first_poll_done_     ? last_error_
                                                   : "no reply within "
                                                         + std::to_string(config_.effectiveCommandTimeout().count()) + " ms";
    stopping_ = true;
    lock.unlock();
    wake_.notify_all();
    thread_.join();
    throw DeviceFault(description_ + ": cannot open: " + why, DeviceFaultKind::Unreachable);
}

void ModbusLink::execute(const std::string &what, Action action, Retry retry)
{
    auto job = std::make_shared<Job>();
    job->what = what;
    job->action = std::move(action);
    job->retry = retry;
    std::unique_lock lock(mutex_);
    if (stopping_ || !thread_.joinable())
        throw DeviceFault(description_ + ": " + what + ": the link is closed", DeviceFaultKind::Unreachable);
    jobs_.push_back(job);
    wake_.notify_all();
    const auto timeout = config_.effectiveCommandTimeout();
    if (!progress_.wait_for(lock, timeout, [&] { return job->done; })) {
        job->abandoned = true;
        throw DeviceFault(description_ + ": " + what + ": no acknowledgement within " + std::to_string(timeout.count())
                              + " ms (timeout)",
                          DeviceFaultKind::Unreachable);
    }
    if (!job->error.empty())
        throw DeviceFault(job->error, job->error_kind);
}

LinkState ModbusLink::state() const
{
    std::lock_guard lock(mutex_);
    return state_;
}

LinkHealth ModbusLink::health() const
{
    std::lock_guard lock(mutex_);
    LinkHealth h;
    h.state = state_;
    h.last_error = replies_ == 0 && failures_ == 0 ? "" : last_error_;
    h.poll_refusal = poll_refusal_;
    h.since_reply_s = replies_ == 0 ? std::numeric_limits<double>::infinity()
                                    : std::chrono::duration<double>(Clock::now() - last_reply_).count();
    h.replies = replies_;
    h.failures = failures_;
    h.reconnects = reconnects_;
    h.polls = polls_;
    if (poll_times_.size() >= 2)
        h.poll_rate_hz = static_cast<double>(poll_times_.size() - 1)
                         / std::chrono::duration<double>(poll_times_.back() - poll_times_.front()).count();
    return h;
}

void ModbusLink::run()
{
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        if (!jobs_.empty()) {
            const std::shared_ptr<Job> job = jobs_.front();
            jobs_.pop_front();
            if (job->abandoned)
                continue;
            lock.unlock();
            runJob(*job);
            lock.lock();
            job->done = true;
            progress_.notify_all();
            continue;
        }
        if (Clock::now() >= next_poll_) {
            lock.unlock();
            pollOnce();
            lock.lock();
            continue;
        }
        wake_.wait_until(lock, next_poll_);
    }
}

void ModbusLink::runJob(Job &job)
{
    // While the link is lost a command gets one try: it may find the device back.
    const bool lost = state() == LinkState::Lost && ever_connected_;
    const int attempts = job.retry == Retry::Never || lost ? 1 : 1 + config_.retries;
    try {
        transact(job.action, attempts);
    } catch (const DeviceFault &e) {
        job.error = e.what();
        job.error_kind = e.kind();
        return;
    } catch (const ModbusError &e) {
        job.error = description_ + ": " + job.what + ": " + e.what();
        if (e.kind() == ModbusError::Kind::Exception)
            return;
        job.error_kind = DeviceFaultKind::Unreachable;  // no reply, or one that could not be read
        if (lost)
            job.error = description_ + ": " + job.what + ": link lost (" + e.what() + ")";
        else if (attempts > 1)
            declareLost(e.what());
        else
            job.error += "; it may or may not have reached the device";
        return;
    } catch (const std::exception &e) {
        job.error = description_ + ": " + job.what + ": " + e.what();
        return;
    }
    pollOnce();
}

void ModbusLink::pollOnce()
{
    // Reconnecting gets one try per back-off; the first poll at open gets every retry.
    const bool lost = state() == LinkState::Lost && ever_connected_;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.poll_rate_hz));
    bool replied = false;
    std::string refusal;
    try {
        transact(poll_, lost ? 1 : 1 + config_.retries);
        replied = true;
    } catch (const ModbusError &e) {
        if (e.kind() == ModbusError::Kind::Exception) {
            replied = true;
            refusal = description_ + ": status read refused: " + e.what();
        } else if (!lost) {
            declareLost(e.what());
        }
    } catch (const std::exception &e) {
        // A reply the device's decoder cannot use (a register map that does not fit).
        replied = true;
        refusal = description_ + ": status reply not understood: " + e.what();
    }
    {
        std::lock_guard lock(mutex_);
        const auto now = Clock::now();
        if (replied) {
            poll_refusal_ = refusal;
            if (refusal.empty()) {
                ++polls_;
                poll_times_.push_back(now);
                if (poll_times_.size() > 20)
                    poll_times_.pop_front();
            }
            next_poll_ = std::max(next_poll_ + period, now);
        } else {
            next_poll_ = now + reconnect_backoff_;
            reconnect_backoff_ = std::min(2 * reconnect_backoff_, config_.reconnect_backoff_max);
        }
        first_poll_done_ = true;
    }
    progress_.notify_all();
    notify();
}

void ModbusLink::transact(const Action &action, int attempts)
{
    for (int i = 0;; ++i) {
        try {
            if (!transport_.isConnected()) {
                transport_.connect();
                if (ever_connected_) {
                    std::lock_guard lock(mutex_);
                    ++reconnects_;
                }
                ever_connected_ = true;
            }
            action(transport_);
            markReply();
            return;
        } catch (const ModbusError &e) {
            if (e.kind() == ModbusError::Kind::Exception) {
                markReply();
                throw;
            }
            transport_.close();
            markFailure(e.what());
            if (i + 1 >= attempts || !pauseUnlessStopping(config_.retry_backoff * (1 << std::min(i, 20))))
                throw;
        }
    }
}

bool ModbusLink::pauseUnlessStopping(std::chrono::milliseconds pause)
{
    std::unique_lock lock(mutex_);
    return !wake_.wait_for(lock, pause, [&] { return stopping_; });
}

void ModbusLink::markReply()
{
    bool changed = false;
    {
        std::lock_guard lock(mutex_);
        ++replies_;
        last_reply_ = Clock::now();
        changed = state_ != LinkState::Connected;
        state_ = LinkState::Connected;
        reconnect_backoff_ = config_.reconnect_backoff_min;
    }
    if (changed)
        notify();
}

void ModbusLink::markFailure(const std::string &error)
{
    bool changed = false;
    {
        std::lock_guard lock(mutex_);
        ++failures_;
        last_error_ = error;
        changed = state_ == LinkState::Connected;
        if (changed)
            state_ = LinkState::Degraded;
    }
    if (changed)
        notify();
}

void ModbusLink::declareLost(const std::string &error)
{
    {
        std::lock_guard lock(mutex_);
        state_ = LinkState::Lost;
        last_error_ = error;
        next_poll_ = Clock::now() + reconnect_backoff_;
    }
    notify();
}

void ModbusLink::notify()
{
    if (listener_)
        listener_();
}

} // namespace starbench::hal::modbus
