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

namespace starbench::simd {

ControlChannel::ControlChannel(const std::string &address, int port, Handler handler) : handler_(std::move(handler))
{
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1)
        throw std::runtime_error("control port: " + address + " is not an IPv4 address");
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int yes = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (listen_fd_ < 0 || bind(listen_fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0
        || listen(listen_fd_, 4) != 0) {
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
    while (!stopping_) {
        pollfd p{listen_fd_, POLLIN, 0};
        if (poll(&p, 1, 100) <= 0)
            continue;
        const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0)
            continue;
        serveClient(fd);
        ::close(fd);
    }
}

void ControlChannel::serveClient(int fd)
{
    std::string pending;
    char buffer[512];
    while (!stopping_) {
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, 100) <= 0)
            continue;
        const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
        if (n <= 0)
            return;
        pending.append(buffer, static_cast<std::size_t>(n));
        for (auto end = pending.find('\n'); end != std::string::npos; end = pending.find('\n')) {
            std::string line = pending.substr(0, end);
            pending.erase(0, end + 1);
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            const std::string reply = handler_(line) + "\n";
            if (send(fd, reply.data(), reply.size(), MSG_NOSIGNAL) < 0)
                return;
        }
        if (pending.size() > 4096)
            return;  // not a line protocol client
    }
}

} // namespace starbench::simd
