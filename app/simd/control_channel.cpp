#include "app/simd/control_channel.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

namespace starbench::simd {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxLineBytes = 4096;  // longer: not a line protocol client

} // namespace

struct ControlChannel::Client {
    int fd = -1;
    std::string pending;  // received, not yet a whole line
    std::string unsent;   // replies not yet taken by the client
    Clock::time_point last_line;     // connected, or its last line answered
    Clock::time_point line_started;  // the first byte of the pending line arrived
    Clock::time_point unsent_since;
};

ControlChannel::ControlChannel(const std::string &address, int port, Handler handler, ControlLimits limits)
    : handler_(std::move(handler)), limits_(limits)
{
    if (limits.idle_timeout.count() < 0 || limits.request_timeout.count() <= 0 || limits.max_clients < 1)
        throw std::runtime_error("control port limits: the idle timeout must be >= 0 ms, the request timeout > 0 ms "
                                 "and the client cap >= 1");
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1)
        throw std::runtime_error("control port: " + address + " is not an IPv4 address");
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    const int yes = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (listen_fd_ < 0 || bind(listen_fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0
        || listen(listen_fd_, 16) != 0) {
        const int err = errno;
        if (listen_fd_ >= 0)
            ::close(listen_fd_);
        throw std::runtime_error("cannot listen for control on " + address + ":" + std::to_string(port) + ": "
                                 + std::strerror(err));
    }
    socklen_t size = sizeof addr;
    getsockname(listen_fd_, reinterpret_cast<sockaddr *>(&addr), &size);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { run(); });
}

ControlChannel::~ControlChannel()
{
    stopping_ = true;
    if (thread_.joinable())
        thread_.join();
    ::close(listen_fd_);
}

void ControlChannel::run()
{
    std::vector<Client> clients;
    std::vector<pollfd> watched;
    while (!stopping_) {
        watched.assign(1, pollfd{listen_fd_, POLLIN, 0});
        for (const Client &c : clients)  // a client with a reply still to take is not read
            watched.push_back(pollfd{c.fd, static_cast<short>(c.unsent.empty() ? POLLIN : POLLOUT), 0});
        if (poll(watched.data(), watched.size(), 100) < 0 && errno != EINTR)
            break;
        for (std::size_t i = clients.size(); i-- > 0;) {
            Client &c = clients[i];
            const short events = watched[i + 1].revents;
            bool keep = true;
            if (events & POLLOUT)
                keep = flush(c);
            else if (events & (POLLIN | POLLHUP | POLLERR))
                keep = receive(c);
            if (!keep || !withinDeadlines(c)) {
                ::close(c.fd);
                clients.erase(clients.begin() + static_cast<std::ptrdiff_t>(i));
            }
        }
        if (watched[0].revents & POLLIN)
            accept(clients);
    }
    for (const Client &c : clients)
        ::close(c.fd);
}

void ControlChannel::accept(std::vector<Client> &clients)
{
    for (;;) {
        const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
        if (fd < 0)
            return;
        if (static_cast<int>(clients.size()) >= limits_.max_clients) {
            const std::string refusal =
                "error: too many control clients (at most " + std::to_string(limits_.max_clients) + ")\n";
            (void)!send(fd, refusal.data(), refusal.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
            ::close(fd);
            continue;
        }
        Client c;
        c.fd = fd;
        c.last_line = Clock::now();
        clients.push_back(std::move(c));
    }
}

bool ControlChannel::receive(Client &c)
{
    char buffer[512];
    const ssize_t n = recv(c.fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n < 0)
        return errno == EAGAIN || errno == EINTR;
    if (n == 0)
        return false;
    if (c.pending.empty())
        c.line_started = Clock::now();
    c.pending.append(buffer, static_cast<std::size_t>(n));
    for (auto end = c.pending.find('\n'); end != std::string::npos; end = c.pending.find('\n')) {
        std::string line = c.pending.substr(0, end);
        c.pending.erase(0, end + 1);
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (c.unsent.empty())
            c.unsent_since = Clock::now();
        c.unsent += handler_(line) + "\n";
        c.last_line = c.line_started = Clock::now();
    }
    return c.pending.size() <= kMaxLineBytes && flush(c);
}

bool ControlChannel::flush(Client &c)
{
    while (!c.unsent.empty()) {
        const ssize_t n = send(c.fd, c.unsent.data(), c.unsent.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0)
            return errno == EAGAIN || errno == EINTR;
        c.unsent.erase(0, static_cast<std::size_t>(n));
    }
    return true;
}

bool ControlChannel::withinDeadlines(Client &c) const
{
    const Clock::time_point now = Clock::now();
    if (!c.unsent.empty())
        return now - c.unsent_since <= limits_.request_timeout;
    if (!c.pending.empty()) {
        if (now - c.line_started <= limits_.request_timeout)
            return true;
        const std::string why = "error: line not finished within " + std::to_string(limits_.request_timeout.count())
                                + " ms\n";
        (void)!send(c.fd, why.data(), why.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        return false;
    }
    return limits_.idle_timeout.count() == 0 || now - c.last_line <= limits_.idle_timeout;
}

} // namespace starbench::simd
