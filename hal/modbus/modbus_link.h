#pragma once

#include "hal/modbus/link_config.h"
#include "hal/modbus/modbus_transport.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace starbench::hal::modbus {

enum class LinkState {
    Connected,  // the last request got a reply
    Degraded,   // a request failed; retrying
    Lost,       // the retries ran out; reconnecting with back-off
};
std::string linkStateName(LinkState state);  // "connected", "degraded", "lost"

struct LinkHealth {
    LinkState state = LinkState::Lost;
    std::string last_error;             // the most recent failure ("" if none yet)
    std::string poll_refusal;           // the device's exception reply to the last poll ("" if it answered)
    double since_reply_s = 0.0;         // since the last reply (infinity: none yet)
    std::uint64_t replies = 0;
    std::uint64_t failures = 0;         // requests without a usable reply
    std::uint64_t reconnects = 0;
    std::uint64_t polls = 0;            // polls that got their reply
    double poll_rate_hz = 0.0;          // measured over the last polls
};

// One Modbus link and the I/O thread that owns it. The thread runs the device's poll at
// the configured rate and the commands queued by callers, one at a time; a failed
// request is retried with back-off (reconnecting first, since a late reply would be
// taken for the next one's); when the retries run out the link is lost and the thread
// reconnects with growing back-off until a poll gets through again.
//
// Threading: every public method may be called from any thread. The poll and command
// actions run on the I/O thread, never concurrently.
class ModbusLink {
public:
    using Action = std::function<void(ModbusTransport &)>;
    enum class Retry { Allowed, Never };  // Never: a command that must not run twice (a relative move)

    // Throws std::invalid_argument naming the field of `config` that is out of range.
    ModbusLink(LinkConfig config, std::string device_name);
    ~ModbusLink();
    ModbusLink(const ModbusLink &) = delete;
    ModbusLink &operator=(const ModbusLink &) = delete;

    // Called on the I/O thread after every poll and every change of state.
    void setListener(std::function<void()> listener);
    // Starts the I/O thread with `poll` and waits for its first reply. Throws DeviceFault
    // naming the device and the reason when it does not come (refused, unreachable, an
    // exception reply to the poll).
    void open(Action poll);
    // Runs `action` on the I/O thread, then a poll (so the cache shows the command's
    // effect), and waits for both at most the command timeout. A failure becomes a
    // DeviceFault naming the device and `what`; a DeviceFault thrown by the action passes
    // as it is. When the wait times out the command is withdrawn if it has not started.
    void execute(const std::string &what, Action action, Retry retry = Retry::Allowed);

    // Stops the I/O thread (pending commands fail); the owner calls it before the state
    // the poll writes goes away. The link stays closed.
    void close();

    LinkState state() const;
    LinkHealth health() const;
    const LinkConfig &config() const { return config_; }
    // "turntable turntable-sim (modbus-tcp 127.0.0.1:1502 unit 1)"
    const std::string &describe() const { return description_; }

private:
    struct Job;
    void run();
    void runJob(Job &job);
    void pollOnce();
    // Runs `action` with up to `attempts` tries; throws the last ModbusError.
    void transact(const Action &action, int attempts);
    bool pauseUnlessStopping(std::chrono::milliseconds pause);
    void markReply();
    void markFailure(const std::string &error);
    void declareLost(const std::string &error);
    void notify();

    const LinkConfig config_;
    const std::string description_;
    ModbusTransport transport_;  // the I/O thread's alone
    Action poll_;
    std::function<void()> listener_;
    bool ever_connected_ = false;

    mutable std::mutex mutex_;
    std::condition_variable wake_;      // the I/O thread: a job, or stop
    std::condition_variable progress_;  // callers: a job done, the first poll done
    std::deque<std::shared_ptr<Job>> jobs_;
    bool stopping_ = false;
    bool first_poll_done_ = false;
    LinkState state_ = LinkState::Lost;
    std::string last_error_ = "not connected yet";
    std::string poll_refusal_;
    std::chrono::steady_clock::time_point last_reply_{};
    std::chrono::steady_clock::time_point next_poll_{};
    std::chrono::milliseconds reconnect_backoff_;
    std::uint64_t replies_ = 0;
    std::uint64_t failures_ = 0;
    std::uint64_t reconnects_ = 0;
    std::uint64_t polls_ = 0;
    std::deque<std::chrono::steady_clock::time_point> poll_times_;
    std::thread thread_;
};

} // namespace starbench::hal::modbus
