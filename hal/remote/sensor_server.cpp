#include "hal/remote/sensor_server.h"

#include "hal/remote/sensor_dispatch.h"
#include "hal/remote/sensor_protocol.h"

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

// A client that starts a message must finish it within this; replies must leave within this.
constexpr std::chrono::seconds kMessageTimeout{5};
constexpr std::chrono::hours kIdleForever{24 * 365};

} // namespace

std::string SensorLinkFaults::describe() const
{
    return "sensor-delay-ms=" + std::to_string(delay_ms) + " sensor-drop-after=" + std::to_string(drop_after);
}

SensorServer::SensorServer(const std::string &address, int port, SensorSource source)
    : address_(address), source_(std::move(source))
{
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
        if (connectionCount() >= kMaxConnections) {
            const auto refusal = errorMessage(0, ErrorCode::ServerFailure,
                                              "too many clients (at most " + std::to_string(kMaxConnections) + ")");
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

void SensorServer::serve(Connection &connection)
{
    const int fd = connection.socket.fd();
    const auto stop = [this] { return stopping(); };
    auto sendReply = [&](const std::vector<std::uint8_t> &message) {
        return sendAll(fd, message.data(), message.size(), SteadyClock::now() + kMessageTimeout).ok();
    };
    std::vector<std::uint8_t> payload;
    int requests = 0;
    while (!stopping()) {
        std::uint8_t head[kHeaderBytes];
        if (!recvExact(fd, head, sizeof head, SteadyClock::now() + kIdleForever, stop).ok())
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
            if (keep_going && !recvExact(fd, payload.data(), payload.size(), SteadyClock::now() + kMessageTimeout, stop).ok())
                return;
            const std::uint32_t id = header.magic == kMagic ? header.request_id : 0;
            if (!sendReply(errorMessage(id, e.code(), e.what())) || !keep_going)
                return;
            continue;
        }
        payload.resize(header.payload_length);
        const IoResult body = recvExact(fd, payload.data(), payload.size(), SteadyClock::now() + kMessageTimeout, stop);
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
