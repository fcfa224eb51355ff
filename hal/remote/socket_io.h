#pragma once

// Blocking TCP I/O with deadlines for the star-sensor protocol: each wait is a poll() on
// the socket, so no call takes longer than its deadline.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace starbench::hal::remote {

using SteadyClock = std::chrono::steady_clock;

// An owned socket file descriptor.
class Socket {
public:
    Socket() = default;
    explicit Socket(int fd) : fd_(fd) {}
    ~Socket() { close(); }
    Socket(Socket &&other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    Socket &operator=(Socket &&other) noexcept;
    Socket(const Socket &) = delete;
    Socket &operator=(const Socket &) = delete;

    int fd() const { return fd_; }
    bool isOpen() const { return fd_ >= 0; }
    void close();
    // Wakes a thread blocked on the socket (its reads see end of file); keeps the descriptor.
    void shutdownBoth() const;

private:
    int fd_ = -1;
};

enum class IoStatus { Ok, Timeout, Closed, Failed, Stopped };
struct IoResult {
    IoStatus status = IoStatus::Ok;
    int error = 0;  // errno for Failed
    bool ok() const { return status == IoStatus::Ok; }
};
// "no reply within 2000 ms", "connection closed by the peer", "recv: Connection reset by peer".
std::string describeIo(const IoResult &result, std::chrono::milliseconds waited);

// Connects to `host` (an IPv4 address or a name) at `port` within `timeout`. Throws
// std::runtime_error saying why ("cannot connect: Connection refused", "no answer to
// connect within 2000 ms", "cannot resolve host \"x\"").
Socket connectTcp(const std::string &host, int port, std::chrono::milliseconds timeout);

// Whether `fd` has something to read at once: on a connection with no request in
// flight, that is the peer's close (or bytes nobody asked for): the link is gone.
bool readableNow(int fd);

// Waits until `fd` has something to read (or its peer has closed) before `deadline`;
// `should_stop` (optional) is asked every 100 ms and ends the wait with Stopped.
IoResult waitReadable(int fd, SteadyClock::time_point deadline, const std::function<bool()> &should_stop = {});

// Sends all of `data` before `deadline`.
IoResult sendAll(int fd, const std::uint8_t *data, std::size_t size, SteadyClock::time_point deadline);
// Reads exactly `size` bytes before `deadline`; `should_stop` (optional) is asked every
// 100 ms and ends the wait with Stopped.
IoResult recvExact(int fd, std::uint8_t *data, std::size_t size, SteadyClock::time_point deadline,
                   const std::function<bool()> &should_stop = {});

} // namespace starbench::hal::remote
