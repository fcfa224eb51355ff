#include "hal/remote/sensor_server.h"

#include "hal/remote/sensor_dispatch.h"
#include "hal/remote/sensor_protocol.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <vector>

namespace starbench::hal::remote {
namespace {

constexpr std::chrono::hours kIdleForever{24 * 365};

} // namespace

std::string SensorLinkFaults::describe() const
{
    return "sensor-delay-ms=" + std::to_string(delay_ms) + " sensor-drop-after=" + std::to_string(drop_after);
}

SensorServer::SensorServer(const std::string &address, int port, SensorSource source, SensorServerLimits limits)
    : address_(address), port_(0), limits_(limits), source_(std::move(source))
{
    if (limits.idle_timeout.count() < 0 || limits.request_timeout.count() <= 0 || limits.max_connections < 1)
        throw std::invalid_argument("star-sensor server limits: the idle timeout must be >= 0 ms, the request timeout "
                                    "> 0 ms and the connection cap >= 1");
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    if (inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1)
        throw SensorServerBindError("cannot listen for the star sensor on " + address + ": not an IPv4 address");
    if (port < 0 || port > 65535)
        throw SensorServerBindError("cannot listen for the star sensor on port " + std::to_string(port)
                                    + ": ports are 0..65535");
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    listener_ = Socket(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
    const int yes = 1;
    if (listener_.isOpen())
        setsockopt(listener_.fd(), SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (!listener_.isOpen() || bind(listener_.fd(), reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0
        || listen(listener_.fd(), 16) != 0)
        throw SensorServerBindError("cannot listen for the star sensor on " + address + ":" + std::to_string(port)
                                    + ": " + std::strerror(errno));
    socklen_t size = sizeof addr;
    getsockname(listener_.fd(), reinterpret_cast<sockaddr *>(&addr), &size);
    port_ = ntohs(addr.sin_port);
    acceptor_ = std::thread([this] { acceptLoop(); });
}

SensorServer::~SensorServer()
{
    stopping_ = true;
    if (acceptor_.joinable())
        acceptor_.join();
    {
        std::lock_guard lock(connections_mutex_);
        for (const auto &c : connections_)
            c->socket.shutdownBoth();
    }
    reap(true);
}

void SensorServer::setFaults(const SensorLinkFaults &faults)
{
    if (faults.delay_ms < 0 || faults.drop_after < 0)
        throw std::invalid_argument("sensor-delay-ms and sensor-drop-after must not be negative");
    std::lock_guard lock(faults_mutex_);
    faults_ = faults;
}

SensorLinkFaults SensorServer::faults() const
{
    std::lock_guard lock(faults_mutex_);
    return faults_;
}

int SensorServer::connectionCount() const
{
    std::lock_guard lock(connections_mutex_);
    int open = 0;
    for (const auto &c : connections_)
        open += c->done ? 0 : 1;
    return open;
}

void SensorServer::pause(int ms) const
{
    const auto until = SteadyClock::now() + std::chrono::milliseconds(ms);
    while (!stopping() && SteadyClock::now() < until)
        std::this_thread::sleep_for(std::min<SteadyClock::duration>(std::chrono::milliseconds(20),
                                                                     until - SteadyClock::now()));
}

void SensorServer::reap(bool all)
{
    std::list<std::unique_ptr<Connection>> ended;
    {
        std::lock_guard lock(connections_mutex_);
        for (auto it = connections_.begin(); it != connections_.end();) {
            if (all || (*it)->done) {
                ended.push_back(std::move(*it));
                it = connections_.erase(it);
            } else {
                ++it;
            }
        }
    }
    for (const auto &c : ended)
        if (c->thread.joinable())
            c->thread.join();
}

void SensorServer::acceptLoop()
{
    while (!stopping()) {
        pollfd p{listener_.fd(), POLLIN, 0};
        if (poll(&p, 1, 100) <= 0)
            continue;
        Socket client(accept4(listener_.fd(), nullptr, nullptr, SOCK_CLOEXEC));
        if (!client.isOpen())
            continue;
        const int yes = 1;
        setsockopt(client.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
        reap(false);
        if (connectionCount() >= limits_.max_connections && !evictIdlest()) {
            const auto refusal = errorMessage(0, ErrorCode::ServerFailure, "too many clients (at most "
                                                                               + std::to_string(limits_.max_connections)
                                                                               + ")");
            sendAll(client.fd(), refusal.data(), refusal.size(), SteadyClock::now() + std::chrono::seconds(1));
            continue;
        }
        auto c = std::make_unique<Connection>();
        c->socket = std::move(client);
        Connection &connection = *c;
        std::lock_guard lock(connections_mutex_);
        connections_.push_back(std::move(c));
        connection.thread = std::thread([this, &connection] {
            serve(connection);
            connection.socket.shutdownBoth();
            connection.done = true;
        });
    }
}

bool SensorServer::evictIdlest()
{
    std::lock_guard lock(connections_mutex_);
    const SteadyClock::rep now = SteadyClock::now().time_since_epoch().count();
    const SteadyClock::rep latest = now - SteadyClock::duration(SensorServerLimits::kEvictableIdle).count();
    Connection *idlest = nullptr;
    SteadyClock::rep idlest_since = 0;
    for (const auto &c : connections_) {
        const SteadyClock::rep since = c->idle_since.load();
        if (!c->done && since != kBusy && since <= latest && (!idlest || since < idlest_since)) {
            idlest = c.get();
            idlest_since = since;
        }
    }
    // Claimed first, so that its thread does not start a request on it: its wait ends
    // on the shutdown and the thread ends.
    if (!idlest || !idlest->idle_since.compare_exchange_strong(idlest_since, kBusy))
        return false;
    idlest->socket.shutdownBoth();
    idlest->done = true;  // its thread is still to be reaped, but it no longer counts
    return true;
}

void SensorServer::serve(Connection &connection)
{
    const int fd = connection.socket.fd();
    const auto stop = [this] { return stopping(); };
    auto sendReply = [&](const std::vector<std::uint8_t> &message) {
        return sendAll(fd, message.data(), message.size(), SteadyClock::now() + limits_.request_timeout).ok();
    };
    const auto idle_timeout = limits_.idle_timeout.count() > 0
                                  ? std::chrono::duration_cast<SteadyClock::duration>(limits_.idle_timeout)
                                  : std::chrono::duration_cast<SteadyClock::duration>(kIdleForever);
    std::vector<std::uint8_t> payload;
    int requests = 0;
    while (!stopping()) {
        // Idle until the first byte of a message, then busy until its reply has left.
        SteadyClock::rep idle_since = SteadyClock::now().time_since_epoch().count();
        connection.idle_since = idle_since;
        if (!waitReadable(fd, SteadyClock::now() + idle_timeout, stop).ok())
            return;  // stopped, or idle past its deadline
        if (!connection.idle_since.compare_exchange_strong(idle_since, kBusy))
            return;  // closed to make room for another client
        std::uint8_t head[kHeaderBytes];
        const ssize_t got = ::recv(fd, head, sizeof head, MSG_DONTWAIT);  // mostly the whole header at once
        if (got == 0 || (got < 0 && errno != EAGAIN && errno != EINTR))
            return;  // closed
        const auto have = static_cast<std::size_t>(std::max<ssize_t>(got, 0));
        const IoResult rest =
            recvExact(fd, head + have, sizeof head - have, SteadyClock::now() + limits_.request_timeout, stop);
        if (rest.status == IoStatus::Timeout) {
            sendReply(errorMessage(0, ErrorCode::Malformed,
                                   "header cut short: fewer than " + std::to_string(kHeaderBytes) + " bytes within "
                                       + std::to_string(limits_.request_timeout.count()) + " ms"));
            return;
        }
        if (!rest.ok())
            return;
        const MessageHeader header = readHeader(head);
        bool keep_going = true;
        try {
            checkHeader(header, kMaxRequestPayload);
        } catch (const ProtocolError &e) {
            // Past a bad magic or an oversized length the framing is lost: reply and close.
            // Another version's message of sane length is skipped and answered.
            keep_going = e.code() == ErrorCode::UnsupportedVersion && header.payload_length <= kMaxRequestPayload;
            payload.resize(keep_going ? header.payload_length : 0);
            if (keep_going
                && !recvExact(fd, payload.data(), payload.size(), SteadyClock::now() + limits_.request_timeout, stop).ok())
                return;
            const std::uint32_t id = header.magic == kMagic ? header.request_id : 0;
            if (!sendReply(errorMessage(id, e.code(), e.what())) || !keep_going)
                return;
            continue;
        }
        payload.resize(header.payload_length);
        const IoResult body =
            recvExact(fd, payload.data(), payload.size(), SteadyClock::now() + limits_.request_timeout, stop);
        if (body.status == IoStatus::Timeout) {
            sendReply(errorMessage(header.request_id, ErrorCode::Malformed,
                                   "truncated " + messageTypeName(header.type) + ": the header announced "
                                       + std::to_string(header.payload_length) + " payload bytes"));
            return;
        }
        if (!body.ok())
            return;
        const SensorLinkFaults faults = this->faults();
        ++requests;
        if (faults.drop_after > 0 && requests > faults.drop_after)
            return;
        // Counted from here until the reply is sent (or the connection given up).
        ++requests_in_progress_;
        struct InProgress {
            std::atomic<int> &count;
            ~InProgress() { --count; }
        } in_progress{requests_in_progress_};
        if (faults.delay_ms > 0)
            pause(faults.delay_ms);
        std::vector<std::uint8_t> reply;
        try {
            const Served served = source_();
            reply = dispatchRequest(*served.sensor, served.clock.get(), header, payload);
        } catch (const std::exception &e) {
            reply = errorMessage(header.request_id, ErrorCode::ServerFailure, e.what());
        }
        if (!sendReply(reply))
            return;
    }
}

} // namespace starbench::hal::remote
