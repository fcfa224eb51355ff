#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>

namespace starbench::simd {

// starbench-simd's control port: a TCP line protocol (one command per line, one reply
// line each) that tests and operators use to inject faults at run time. Serves one
// client at a time on its own thread.
class ControlChannel {
public:
    using Handler = std::function<std::string(const std::string &line)>;

    // Listens on `address`:`port` (0: a free port). Throws std::runtime_error naming
    // the address and why.
    ControlChannel(const std::string &address, int port, Handler handler);
    ~ControlChannel();
    ControlChannel(const ControlChannel &) = delete;
    ControlChannel &operator=(const ControlChannel &) = delete;

    int port() const { return port_; }

private:
    void run();
    void serveClient(int fd);

    Handler handler_;
    int listen_fd_ = -1;
    int port_ = 0;
    std::atomic<bool> stopping_{false};
    std::thread thread_;
};

} // namespace starbench::simd
