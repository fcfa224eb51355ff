#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace starbench::simd {

// How long a control client may keep its connection without using it, and how many may.
struct ControlLimits {
    std::chrono::milliseconds idle_timeout{60000};    // nothing sent for this long: closed (0: never)
    std::chrono::milliseconds request_timeout{5000};  // a line begun must end within this; a reply leave within it
    int max_clients = 16;                             // one more is told "error: too many control clients" and closed
};

// starbench-simd's control port: a TCP line protocol (one command per line, one reply
// line each) that tests and operators use to inject faults at run time. One thread
// serves every client, each with its own buffers on non-blocking sockets, so a client
// that is silent or slow never holds up another.
class ControlChannel {
public:
    using Handler = std::function<std::string(const std::string &line)>;

    // Listens on `address`:`port` (0: a free port). Throws std::runtime_error naming
    // the address and why.
    ControlChannel(const std::string &address, int port, Handler handler, ControlLimits limits = {});
    ~ControlChannel();
    ControlChannel(const ControlChannel &) = delete;
    ControlChannel &operator=(const ControlChannel &) = delete;

    int port() const { return port_; }

private:
    struct Client;
    void run();
    void accept(std::vector<Client> &clients);
    // Reads what `client` sent and answers its whole lines; false when it is to be closed.
    bool receive(Client &client);
    bool flush(Client &client);
    bool withinDeadlines(Client &client) const;

    Handler handler_;
    ControlLimits limits_;
    int listen_fd_ = -1;
    int port_ = 0;
    std::atomic<bool> stopping_{false};
    std::thread thread_;
};

} // namespace starbench::simd
