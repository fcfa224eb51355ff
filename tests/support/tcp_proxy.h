#pragma once

// A TCP proxy between a client on loopback and a server on a unix socket, for the tests of
// a network that fails mid-transfer: cut() ends every connection at once, as a dead link
// would (the client's side reset, the server's side closed, nothing further delivered),
// and the proxy goes on accepting new connections, as a link that comes back.
#include <arpa/inet.h>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace starbench::testing_support {

class TcpProxy {
public:
    explicit TcpProxy(std::string upstream_unix_socket) : upstream_(std::move(upstream_unix_socket))
    {
        listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t size = sizeof a;
        if (listen_fd_ < 0 || bind(listen_fd_, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0 ||
            listen(listen_fd_, 16) != 0 || getsockname(listen_fd_, reinterpret_cast<sockaddr *>(&a), &size) != 0)
            throw std::runtime_error(std::string("tcp proxy: cannot listen on loopback: ") + std::strerror(errno));
        port_ = ntohs(a.sin_port);
        if (pipe(wake_) != 0)
            throw std::runtime_error("tcp proxy: no pipe");
        thread_ = std::thread([this] { loop(); });
    }
    ~TcpProxy()
    {
        stop_ = true;
        wake();
        thread_.join();
        for (const Pair &p : pairs_) {
            close(p.client);
            close(p.server);
        }
        close(listen_fd_);
        close(wake_[0]);
        close(wake_[1]);
    }
    TcpProxy(const TcpProxy &) = delete;
    TcpProxy &operator=(const TcpProxy &) = delete;

    int port() const { return port_; }
    // Bytes carried from clients to the server so far.
    std::uint64_t bytesToServer() const { return to_server_; }
    // Ends every open connection; returns once they are ended.
    void cut()
    {
        std::unique_lock lock(mutex_);
        const int done = cuts_done_;
        cut_requested_ = true;
        wake();
        cut_done_.wait(lock, [&] { return cuts_done_ > done; });
    }

private:
    struct Pair {
        int client, server;
    };

    void wake() const
    {
        const char byte = 1;
        [[maybe_unused]] const auto written = write(wake_[1], &byte, 1);
    }

    int connectUpstream() const
    {
        const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
        sockaddr_un a{};
        a.sun_family = AF_UNIX;
        std::strncpy(a.sun_path, upstream_.c_str(), sizeof a.sun_path - 1);
        if (fd >= 0 && connect(fd, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0)
            return fd;
        if (fd >= 0)
            close(fd);
        return -1;
    }

    static void resetAndClose(int fd)
    {
        const linger hard{1, 0}; // a reset, not an orderly close: the link is gone
        setsockopt(fd, SOL_SOCKET, SO_LINGER, &hard, sizeof hard);
        close(fd);
    }

    // Copies what `from` has to `to`; false when either side is finished.
    bool carry(int from, int to, bool counts)
    {
        char buffer[65536];
        const ssize_t n = read(from, buffer, sizeof buffer);
        if (n <= 0)
            return false;
        for (ssize_t sent = 0; sent < n;) {
            const ssize_t m = send(to, buffer + sent, static_cast<std::size_t>(n - sent), MSG_NOSIGNAL);
            if (m <= 0)
                return false;
            sent += m;
        }
        if (counts)
            to_server_ += static_cast<std::uint64_t>(n);
        return true;
    }

    void loop()
    {
        while (!stop_) {
            std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
            for (const Pair &p : pairs_) {
                fds.push_back({p.client, POLLIN, 0});
                fds.push_back({p.server, POLLIN, 0});
            }
            if (poll(fds.data(), fds.size(), -1) < 0)
                continue;
            if (fds[1].revents != 0) {
                char drain[64];
                [[maybe_unused]] const auto n = read(wake_[0], drain, sizeof drain);
            }
            {
                std::lock_guard lock(mutex_);
                if (cut_requested_) {
                    for (const Pair &p : pairs_) {
                        resetAndClose(p.client);
                        close(p.server);
                    }
                    pairs_.clear();
                    cut_requested_ = false;
                    ++cuts_done_;
                    cut_done_.notify_all();
                    continue;
                }
            }
            std::vector<Pair> kept;
            for (std::size_t i = 0; i < pairs_.size(); ++i) {
                const Pair p = pairs_[i];
                const pollfd &c = fds[2 + 2 * i], &s = fds[3 + 2 * i];
                bool open = true;
                if (c.revents != 0)
                    open = carry(p.client, p.server, true);
                if (open && s.revents != 0)
                    open = carry(p.server, p.client, false);
                if (open) {
                    kept.push_back(p);
                } else {
                    close(p.client);
                    close(p.server);
                }
            }
            pairs_ = std::move(kept);
            if (fds[0].revents & POLLIN) {
                const int client = accept(listen_fd_, nullptr, nullptr);
                if (client >= 0) {
                    const int server = connectUpstream();
                    if (server >= 0)
                        pairs_.push_back({client, server});
                    else
                        close(client);
                }
            }
        }
    }

    std::string upstream_;
    int listen_fd_ = -1;
    int port_ = 0;
    int wake_[2] = {-1, -1};
    std::vector<Pair> pairs_; // the loop's only
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> to_server_{0};
    std::mutex mutex_;
    std::condition_variable cut_done_;
    bool cut_requested_ = false;
    int cuts_done_ = 0;
    std::thread thread_;
};

} // namespace starbench::testing_support
