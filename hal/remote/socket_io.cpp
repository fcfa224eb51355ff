#include "hal/remote/socket_io.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace starbench::hal::remote {
namespace {

int millisecondsUntil(SteadyClock::time_point deadline, int at_most_ms)
{
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now()).count();
    return static_cast<int>(std::clamp<long long>(left, 0, at_most_ms));
}

// Waits for `events` on `fd` until `deadline`; 1 ready, 0 timed out, -1 failed (errno set).
int waitFor(int fd, short events, SteadyClock::time_point deadline, const std::function<bool()> &should_stop,
            bool &stopped)
{
    for (;;) {
        if (should_stop && should_stop()) {
            stopped = true;
            return 0;
        }
        const int wait_ms = millisecondsUntil(deadline, should_stop ? 100 : 1000000);
        pollfd p{fd, events, 0};
        const int ready = poll(&p, 1, wait_ms);
        if (ready > 0)
            return 1;
        if (ready < 0 && errno != EINTR)
            return -1;
        if (ready == 0 && SteadyClock::now() >= deadline)
            return 0;
    }
}

} // namespace

Socket &Socket::operator=(Socket &&other) noexcept
{
    if (this != &other) {
        close();
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

void Socket::close()
{
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
}

void Socket::shutdownBoth() const
{
    if (fd_ >= 0)
        ::shutdown(fd_, SHUT_RDWR);
}

std::string describeIo(const IoResult &result, std::chrono::milliseconds waited)
{
    switch (result.status) {
    case IoStatus::Ok: return "ok";
    case IoStatus::Timeout: return "no reply within " + std::to_string(waited.count()) + " ms";
    case IoStatus::Closed: return "connection closed by the peer";
    case IoStatus::Stopped: return "stopped";
    case IoStatus::Failed: break;
    }
    return std::string("link failed: ") + std::strerror(result.error);
}

Socket connectTcp(const std::string &host, int port, std::chrono::milliseconds timeout)
{
    if (port < 1 || port > 65535)
        throw std::runtime_error("port " + std::to_string(port) + " is outside 1 .. 65535");
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo *found = nullptr;
    if (const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0 || !found)
        throw std::runtime_error("cannot resolve host \"" + host + "\": " + gai_strerror(rc));
    sockaddr_in addr{};
    std::memcpy(&addr, found->ai_addr, sizeof addr);
    freeaddrinfo(found);

    Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
    if (!s.isOpen())
        throw std::runtime_error(std::string("cannot open a socket: ") + std::strerror(errno));
    if (::connect(s.fd(), reinterpret_cast<const sockaddr *>(&addr), sizeof addr) != 0) {
        if (errno != EINPROGRESS)
            throw std::runtime_error(std::string("cannot connect: ") + std::strerror(errno));
        bool stopped = false;
        const int ready = waitFor(s.fd(), POLLOUT, SteadyClock::now() + timeout, {}, stopped);
        if (ready == 0)
            throw std::runtime_error("no answer to connect within " + std::to_string(timeout.count()) + " ms");
        int error = 0;
        socklen_t size = sizeof error;
        if (ready < 0 || getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &error, &size) != 0)
            error = errno;
        if (error != 0)
            throw std::runtime_error(std::string("cannot connect: ") + std::strerror(error));
    }
    // Blocking from here on: every wait is a poll with a deadline.
    fcntl(s.fd(), F_SETFL, fcntl(s.fd(), F_GETFL) & ~O_NONBLOCK);
    const int yes = 1;
    setsockopt(s.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    return s;
}

bool readableNow(int fd)
{
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, 0) > 0;
}

IoResult waitReadable(int fd, SteadyClock::time_point deadline, const std::function<bool()> &should_stop)
{
    bool stopped = false;
    const int ready = waitFor(fd, POLLIN, deadline, should_stop, stopped);
    if (stopped)
        return {IoStatus::Stopped};
    if (ready == 0)
        return {IoStatus::Timeout};
    if (ready < 0)
        return {IoStatus::Failed, errno};
    return {};
}

IoResult sendAll(int fd, const std::uint8_t *data, std::size_t size, SteadyClock::time_point deadline)
{
    std::size_t sent = 0;
    while (sent < size) {
        bool stopped = false;
        const int ready = waitFor(fd, POLLOUT, deadline, {}, stopped);
        if (ready == 0)
            return {IoStatus::Timeout};
        if (ready < 0)
            return {IoStatus::Failed, errno};
        const ssize_t n = ::send(fd, data + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EAGAIN || errno == EINTR)
                continue;
            return {errno == EPIPE || errno == ECONNRESET ? IoStatus::Closed : IoStatus::Failed, errno};
        }
        sent += static_cast<std::size_t>(n);
    }
    return {};
}

IoResult recvExact(int fd, std::uint8_t *data, std::size_t size, SteadyClock::time_point deadline,
                   const std::function<bool()> &should_stop)
{
    std::size_t got = 0;
    while (got < size) {
        if (const IoResult ready = waitReadable(fd, deadline, should_stop); !ready.ok())
            return ready;
        const ssize_t n = ::recv(fd, data + got, size - got, MSG_DONTWAIT);
        if (n == 0)
            return {IoStatus::Closed};
        if (n < 0) {
            if (errno == EAGAIN || errno == EINTR)
                continue;
            return {errno == ECONNRESET ? IoStatus::Closed : IoStatus::Failed, errno};
        }
        got += static_cast<std::size_t>(n);
    }
    return {};
}

} // namespace starbench::hal::remote
