#include "hal/modbus/modbus_server.h"

#include "hal/modbus/pseudo_terminal.h"
#include "hal/modbus/request_decode.h"
#include "hal/modbus/request_framing.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <modbus.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

namespace starbench::hal::modbus {

namespace {
modbus_t *asContext(void *p) { return static_cast<modbus_t *>(p); }
// What one connection buffers of requests not yet answered: a few requests' worth.
constexpr std::size_t kMaxBufferedInput = 4 * MODBUS_TCP_MAX_ADU_LENGTH;
} // namespace

std::string ServerFaults::describe() const
{
    return "delay-ms=" + std::to_string(delay_ms) + " exception=" + std::to_string(exception_code)
           + " drop-after=" + std::to_string(drop_after) + " corrupt=" + (corrupt ? "1" : "0");
}

// A TCP client on the server's shared context, or a serial line with its own RTU
// context and pseudo-terminal, answering for one unit. Both non-blocking, with what has
// arrived of the next request and what has not yet left of the last reply.
struct ModbusServer::Connection {
    int fd = -1;
    int requests = 0;
    modbus_t *ctx = nullptr;
    bool serial = false;
    int unit_id = -1;  // serial lines only
    PseudoTerminal terminal;
    std::vector<std::uint8_t> input;
    std::vector<std::uint8_t> output;
    Clock::time_point last_answered;    // connected, or the last request answered (idle deadline)
    Clock::time_point request_started;  // the first byte of the buffered request arrived
    Clock::time_point last_byte;        // serial lines: the last byte arrived
    Clock::time_point output_since;     // the unsent reply was made
    bool held = false;                  // a whole request waits for its delay (fault delay-ms)
    Clock::time_point held_until;
    bool idle() const { return input.empty() && output.empty() && !held; }
    ~Connection()
    {
        if (!serial)
            return;
        closePseudoTerminal(terminal);
        modbus_free(ctx);
    }
};

struct ModbusServer::Unit {
    ServedUnit *unit = nullptr;
    modbus_mapping_t *mapping = nullptr;
    ~Unit() { modbus_mapping_free(mapping); }
};

ModbusServer::ModbusServer(const std::string &address, int port, ServerLimits limits)
    : address_(address), limits_(limits)
{
    if (limits.idle_timeout.count() < 0 || limits.request_timeout.count() <= 0 || limits.max_connections < 1)
        throw std::invalid_argument("Modbus server limits: the idle timeout must be >= 0 ms, the request timeout > 0 ms "
                                    "and the connection cap >= 1");
    in_addr parsed{};
    if (inet_pton(AF_INET, address.c_str(), &parsed) != 1)
        throw ServerBindError("cannot listen on " + address + ": not an IPv4 address");
    if (port < 0 || port > 65535)
        throw ServerBindError("cannot listen on port " + std::to_string(port) + ": ports are 0..65535");
    modbus_t *ctx = modbus_new_tcp(address.c_str(), port);
    if (!ctx)
        throw ServerBindError("cannot set up a Modbus TCP server: " + std::string(modbus_strerror(errno)));
    ctx_ = ctx;
    listen_fd_ = modbus_tcp_listen(ctx, 16);
    if (listen_fd_ < 0) {
        const int err = errno;
        modbus_free(ctx);
        ctx_ = nullptr;
        throw ServerBindError("cannot listen on " + address + ":" + std::to_string(port) + ": " + std::strerror(err));
    }
    fcntl(listen_fd_, F_SETFD, FD_CLOEXEC);
    fcntl(listen_fd_, F_SETFL, fcntl(listen_fd_, F_GETFL) | O_NONBLOCK);
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, capture_fds_) != 0) {
        const int err = errno;
        ::close(listen_fd_);
        modbus_free(ctx);
        ctx_ = nullptr;
        throw ServerBindError(std::string("cannot set up the reply buffer: ") + std::strerror(err));
    }
    sockaddr_in bound{};
    socklen_t size = sizeof bound;
    getsockname(listen_fd_, reinterpret_cast<sockaddr *>(&bound), &size);
    port_ = ntohs(bound.sin_port);
}

ModbusServer::~ModbusServer()
{
    for (const auto &c : connections_)
        ::close(c->fd);
    serial_lines_.clear();
    if (listen_fd_ >= 0)
        ::close(listen_fd_);
    for (const int fd : capture_fds_)
        if (fd >= 0)
            ::close(fd);
    units_.clear();
    if (ctx_)
        modbus_free(asContext(ctx_));
}

void ModbusServer::addUnit(int unit_id, ServedUnit &unit)
{
    if (unit_id < 0 || unit_id > 255)
        throw std::invalid_argument("a Modbus unit identifier is 0..255, got " + std::to_string(unit_id));
    if (units_.count(unit_id))
        throw std::invalid_argument("unit " + std::to_string(unit_id) + " is served already");
    const RegisterBank &b = unit.bank();
    auto u = std::make_unique<Unit>();
    u->unit = &unit;
    u->mapping = modbus_mapping_new(b.size(Table::Coil), b.size(Table::DiscreteInput), b.size(Table::Holding),
                                    b.size(Table::Input));
    if (!u->mapping)
        throw std::runtime_error("cannot allocate the tables of unit " + std::to_string(unit_id));
    units_[unit_id] = std::move(u);
}

std::string ModbusServer::addSerialLine(int unit_id)
{
    if (!units_.count(unit_id))
        throw std::invalid_argument("unit " + std::to_string(unit_id) + " is not served, so it has no serial line");
    auto line = std::make_unique<Connection>();
    line->serial = true;
    line->unit_id = unit_id;
    try {
        line->terminal = openPseudoTerminal();
    } catch (const std::runtime_error &e) {
        throw ServerBindError(e.what());
    }
    line->fd = line->terminal.master_fd;
    fcntl(line->fd, F_SETFL, fcntl(line->fd, F_GETFL) | O_NONBLOCK);
    // The device name only labels the context: the server never opens it, it talks on
    // the master end.
    line->ctx = modbus_new_rtu(line->terminal.device.c_str(), 19200, 'N', 8, 1);
    if (!line->ctx)
        throw ServerBindError("cannot set up a Modbus RTU line: " + std::string(modbus_strerror(errno)));
    modbus_set_slave(line->ctx, unit_id);
    const std::string device = line->terminal.device;
    serial_lines_.push_back(std::move(line));
    return device;
}

void ModbusServer::setFaults(const ServerFaults &faults)
{
    if (faults.exception_code < 0 || faults.exception_code >= MODBUS_EXCEPTION_MAX)
        throw std::invalid_argument("a Modbus exception code to inject is 1.." + std::to_string(MODBUS_EXCEPTION_MAX - 1)
                                    + " (0: off), got " + std::to_string(faults.exception_code));
    if (faults.delay_ms < 0 || faults.drop_after < 0)
        throw std::invalid_argument("delay-ms and drop-after must not be negative");
    std::lock_guard lock(faults_mutex_);
    faults_ = faults;
}

ServerFaults ModbusServer::faults() const
{
    std::lock_guard lock(faults_mutex_);
    return faults_;
}

void ModbusServer::run(const std::function<bool()> &should_stop)
{
    while (!should_stop()) {
        fd_set readable;
        fd_set writable;
        FD_ZERO(&readable);
        FD_ZERO(&writable);
        FD_SET(listen_fd_, &readable);
        int max_fd = listen_fd_;
        auto watch = [&](const Connection &c) {
            // A connection with a reply still to send is not read: one request in hand at a time.
            if (!c.output.empty())
                FD_SET(c.fd, &writable);
            else if (!c.held && c.input.size() < kMaxBufferedInput)
                FD_SET(c.fd, &readable);
            max_fd = std::max(max_fd, c.fd);
        };
        for (const auto &c : connections_)
            watch(*c);
        for (const auto &l : serial_lines_)
            watch(*l);
        const auto wake = nextWake(Clock::now());
        timeval wait{0, static_cast<suseconds_t>(wake.count())};
        const int ready = select(max_fd + 1, &readable, &writable, nullptr, &wait);
        if (ready < 0) {
            if (errno == EINTR)
                continue;
            throw std::runtime_error(std::string("select failed: ") + std::strerror(errno));
        }
        const Clock::time_point now = Clock::now();
        auto step = [&](Connection &c) {
            if (FD_ISSET(c.fd, &writable) && !flush(c, now))
                return false;
            if (FD_ISSET(c.fd, &readable) && !receive(c, now))
                return false;
            return answerBuffered(c, now) && withinDeadlines(c, now);
        };
        for (auto it = connections_.begin(); it != connections_.end();) {
            if (step(**it)) {
                ++it;
            } else {
                ::close((*it)->fd);
                it = connections_.erase(it);
            }
        }
        for (const auto &l : serial_lines_)
            step(*l);  // a serial line is never closed: it drops what it cannot use
        if (ready > 0 && FD_ISSET(listen_fd_, &readable))
            accept(now);
    }
}

std::chrono::microseconds ModbusServer::nextWake(Clock::time_point now) const
{
    auto wake = std::chrono::microseconds(50000);
    auto consider = [&](const Connection &c) {
        if (c.held)
            wake = std::clamp(std::chrono::duration_cast<std::chrono::microseconds>(c.held_until - now),
                              std::chrono::microseconds(0), wake);
    };
    for (const auto &c : connections_)
        consider(*c);
    for (const auto &l : serial_lines_)
        consider(*l);
    return wake;
}

void ModbusServer::accept(Clock::time_point now)
{
    for (;;) {
        const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0)
            return;  // none left (EAGAIN), or one that went before it was taken
        if (fd >= FD_SETSIZE) {  // select() cannot watch it
            ::close(fd);
            continue;
        }
        if (static_cast<int>(connections_.size()) >= limits_.max_connections) {
            // Full: the client idle longest makes room, if one has been idle long enough;
            // else the newcomer is refused, closed before it is read.
            auto longest = connections_.end();
            for (auto it = connections_.begin(); it != connections_.end(); ++it)
                if ((*it)->idle() && now - (*it)->last_answered >= ServerLimits::kEvictableIdle
                    && (longest == connections_.end() || (*it)->last_answered < (*longest)->last_answered))
                    longest = it;
            if (longest == connections_.end()) {
                ::close(fd);
                continue;
            }
            ::close((*longest)->fd);
            connections_.erase(longest);
        }
        const int yes = 1;
        setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
        auto c = std::make_unique<Connection>();
        c->fd = fd;
        c->ctx = asContext(ctx_);
        c->last_answered = now;
        connections_.push_back(std::move(c));
    }
}

bool ModbusServer::receive(Connection &c, Clock::time_point now)
{
    std::uint8_t bytes[kMaxBufferedInput];
    const std::size_t room = kMaxBufferedInput - c.input.size();
    const ssize_t n = c.serial ? ::read(c.fd, bytes, room) : ::recv(c.fd, bytes, room, MSG_DONTWAIT);
    if (n < 0)
        return errno == EAGAIN || errno == EINTR || c.serial;
    if (n == 0)
        return c.serial;  // a TCP client went away; a line whose client closed it stays
    if (c.input.empty())
        c.request_started = now;
    c.last_byte = now;
    c.input.insert(c.input.end(), bytes, bytes + n);
    return true;
}

bool ModbusServer::answerBuffered(Connection &c, Clock::time_point now)
{
    while (c.output.empty() && !c.input.empty()) {
        const FrameScan frame = c.serial ? scanRtuRequest(c.input.data(), c.input.size())
                                         : scanTcpRequest(c.input.data(), c.input.size());
        if (frame.status == FrameScan::Status::NeedMore)
            return true;
        if (frame.status == FrameScan::Status::Bad && !c.serial)
            return false;  // the framing is lost
        if (frame.status == FrameScan::Status::Bad || (c.serial && !rtuCrcMatches(c.input.data(), frame.length))) {
            c.input.clear();  // line noise: start over on what comes next
            tcflush(c.fd, TCIFLUSH);
            return true;
        }
        const auto length = static_cast<int>(frame.length);
        // libmodbus reads a request by its function's fields: hand it a whole ADU's room.
        std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH] = {};
        std::copy(c.input.begin(), c.input.begin() + length, query);
        auto consume = [&] {
            c.input.erase(c.input.begin(), c.input.begin() + length);
            c.request_started = now;
        };
        if (c.serial) {
            if (c.input[0] != c.unit_id && c.input[0] != MODBUS_BROADCAST_ADDRESS) {  // another unit's
                consume();
                continue;
            }
        }
        const ServerFaults faults = this->faults();
        if (!c.held) {  // a request that has just become whole
            ++c.requests;
            if (faults.drop_after > 0 && c.requests > faults.drop_after) {
                if (!c.serial)
                    return false;
                // A serial line has no connection to drop: it loses this request's frame.
                c.requests = 0;
                consume();
                continue;
            }
            if (faults.delay_ms > 0) {
                c.held = true;
                c.held_until = now + std::chrono::milliseconds(faults.delay_ms);
            }
        }
        if (c.held && now < c.held_until)
            return true;
        c.held = false;
        handle(c, query, length, faults, !frame.why.empty());
        consume();
        c.last_answered = now;
        if (!flush(c, now))
            return false;
    }
    return true;
}

bool ModbusServer::flush(Connection &c, Clock::time_point now)
{
    while (!c.output.empty()) {
        const ssize_t n = c.serial ? ::write(c.fd, c.output.data(), c.output.size())
                                   : ::send(c.fd, c.output.data(), c.output.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) {
            c.output.erase(c.output.begin(), c.output.begin() + n);
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EINTR))
            break;
        if (!c.serial)
            return false;
        c.output.clear();  // a line that takes nothing: the reply is lost, as on a dead wire
    }
    if (c.output.empty())
        c.output_since = now;
    return true;
}

bool ModbusServer::withinDeadlines(Connection &c, Clock::time_point now) const
{
    if (c.serial) {
        if (!c.input.empty() && !c.held && now - c.last_byte > kRtuFrameSilence)
            c.input.clear();  // a frame cut short: line noise
        if (!c.output.empty() && now - c.output_since > limits_.request_timeout)
            c.output.clear();  // nobody reads the line
        return true;
    }
    if (!c.output.empty())
        return now - c.output_since <= limits_.request_timeout;
    if (!c.input.empty() && !c.held)
        return now - c.request_started <= limits_.request_timeout;
    if (c.idle() && limits_.idle_timeout.count() > 0)
        return now - c.last_answered <= limits_.idle_timeout;
    return true;
}

void ModbusServer::handle(Connection &connection, const std::uint8_t *query, int length, const ServerFaults &faults,
                          bool malformed)
{
    modbus_t *ctx = connection.ctx;
    const int header = modbus_get_header_length(ctx);
    const int unit_id = connection.serial ? connection.unit_id : query[header - 1];
    auto exception = [&](int code) {
        captureReply(connection, faults.corrupt,
                     [&] { modbus_reply_exception(ctx, query, static_cast<unsigned>(code)); });
    };
    if (faults.exception_code > 0)
        return exception(faults.exception_code);
    if (malformed)
        return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const auto found = units_.find(unit_id);
    if (found == units_.end())
        return exception(MODBUS_EXCEPTION_GATEWAY_TARGET);
    Unit &u = *found->second;

    std::lock_guard lock(unit_mutex_);
    if (const int code = u.unit->refresh(); code != 0) {
        if (code != kNoReply)
            exception(code);
        return;
    }
    WriteRequest request;
    if (const int code = decodeWriteRequest(query, length, header, u.unit->bank(), request); code > 0)
        return exception(code);
    else if (code == 0) {
        if (const int refused = u.unit->write(request); refused != 0) {
            if (refused != kNoReply)
                exception(refused);
            return;
        }
    }
    const RegisterBank &bank = u.unit->bank();
    std::copy(bank.bits(Table::Coil).begin(), bank.bits(Table::Coil).end(), u.mapping->tab_bits);
    std::copy(bank.bits(Table::DiscreteInput).begin(), bank.bits(Table::DiscreteInput).end(), u.mapping->tab_input_bits);
    std::copy(bank.words(Table::Holding).begin(), bank.words(Table::Holding).end(), u.mapping->tab_registers);
    std::copy(bank.words(Table::Input).begin(), bank.words(Table::Input).end(), u.mapping->tab_input_registers);
    captureReply(connection, faults.corrupt, [&] { modbus_reply(ctx, query, length, u.mapping); });
}

void ModbusServer::captureReply(Connection &connection, bool corrupt, const std::function<void()> &produce)
{
    modbus_set_socket(connection.ctx, capture_fds_[0]);
    produce();
    // One write of at most an ADU into an empty local stream socket: one read takes it whole.
    std::uint8_t reply[MODBUS_TCP_MAX_ADU_LENGTH];
    const ssize_t n = recv(capture_fds_[1], reply, sizeof reply, 0);
    if (n <= 0)
        return;  // no reply (a broadcast on a serial line)
    if (corrupt && n >= 2) {
        // Garbled: over TCP with its transaction identifier changed (a crossed reply), on a
        // serial line with its CRC broken (line noise).
        const ssize_t garbled = connection.serial ? n - 1 : 0;
        reply[garbled] = static_cast<std::uint8_t>(reply[garbled] ^ 0x5A);
    }
    if (connection.output.empty())
        connection.output_since = Clock::now();
    connection.output.insert(connection.output.end(), reply, reply + n);
}

} // namespace starbench::hal::modbus
