#pragma once

// A starbench-simd process for the Modbus tests: started on free ports, its ports read
// from what it prints, stopped at the end; and a client for its control port.
#include "hal/modbus/link_config.h"

#include <chrono>
#include <functional>
#include <map>
#include <gtest/gtest.h>
#include <string>
#include <sys/types.h>
#include <thread>
#include <vector>

namespace starbench::testing_support {

class SimdProcess {
public:
    // Starts starbench-simd with `args` (and --port 0 unless `args` has a --port) and
    // waits for its "serving modbus-tcp on" line. Throws std::runtime_error with the
    // process's output when it does not come within five seconds.
    explicit SimdProcess(std::vector<std::string> args = {});
    ~SimdProcess();  // SIGTERM, then SIGKILL if it has not gone within five seconds
    SimdProcess(const SimdProcess &) = delete;
    SimdProcess &operator=(const SimdProcess &) = delete;

    int port() const { return port_; }
    int controlPort() const { return control_port_; }
    // Sends one line to the control port and returns the reply line.
    std::string control(const std::string &line) const;
    // SIGKILL and reap: the device vanishes without a goodbye.
    void kill();
    // SIGTERM (or `signal`) and reap; returns the exit code (-1 if killed by a signal).
    int stop(int signal_number = 15);
    const std::string &output() const { return output_; }
    // A link to this process's unit with the short timeouts the tests use.
    hal::modbus::LinkConfig link(int unit_id) const;
    // A Modbus RTU link to this process's serial line for `unit_id` (simd started with
    // --rtu or --rtu-links), with the same short timeouts. Throws when there is none.
    hal::modbus::LinkConfig serialLink(int unit_id) const;
    const std::map<int, std::string> &serialDevices() const { return serial_devices_; }

private:
    pid_t pid_ = -1;
    int out_fd_ = -1;
    int port_ = 0;
    int control_port_ = 0;
    std::string output_;
    std::map<int, std::string> serial_devices_;  // unit -> the path simd printed
};

struct ProcessResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};
// Runs starbench-simd with `args` until it exits (SIGKILL after `timeout`).
ProcessResult runSimd(const std::vector<std::string> &args, std::chrono::milliseconds timeout);
// Runs a program until it exits; `input` is written to its stdin.
ProcessResult runProgram(const std::vector<std::string> &argv, const std::string &input,
                         std::chrono::milliseconds timeout);

// The short link timings of the tests: 200 ms response timeout, one retry, quick reconnects.
hal::modbus::LinkConfig testLink(int port, int unit_id);

// True once `condition` holds, polled every 10 ms for at most `within`.
template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds within)
{
    const auto deadline = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < deadline) {
        if (condition())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return condition();
}

// The text of the hal::DeviceFault `call` throws, or "(no fault)".
std::string faultOf(const std::function<void()> &call);

inline double secondsSince(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// EXPECT_CONTAINS(text, part): `text` has `part` in it.
inline testing::AssertionResult assertContains(const char *text_expr, const char *, const std::string &text,
                                               const std::string &part)
{
    if (text.find(part) != std::string::npos)
        return testing::AssertionSuccess();
    return testing::AssertionFailure() << text_expr << " is \"" << text << "\", which lacks \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::starbench::testing_support::assertContains, text, part)

} // namespace starbench::testing_support
