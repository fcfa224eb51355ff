#include "hal/modbus/modbus_server.h"

#include "hal/modbus/pseudo_terminal.h"
#include "hal/modbus/request_decode.h"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <modbus.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <termios.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::modbus {

namespace {
modbus_t *asContext(void *p) { return static_cast<modbus_t *>(p); }
} // namespace

std::string ServerFaults::describe() const
{
    return "delay-ms=" + std::to_string(delay_ms) + " exception=" + std::to_string(exception_code)
           + " drop-after=" + std::to_string(drop_after) + " corrupt=" + (corrupt ? "1" : "0");
}

// A TCP client on the server's shared context, or a serial line with its own RTU
// context and pseudo-terminal, answering for one unit.
struct ModbusServer::Connection {
    int fd = -1;
    int requests = 0;
    modbus_t *ctx = nullptr;
    bool serial = false;
    int unit_id = -1;  // serial lines only
    PseudoTerminal terminal;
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

ModbusServer::ModbusServer(const std::string &address, int port) : address_(address)
{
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
    // The device name only labels the context: the server never opens it, it talks on
    // the master end.
    line->ctx = modbus_new_rtu(line->terminal.device.c_str(), 19200, 'N', 8, 1);
    if (!line->ctx)
        throw ServerBindError("cannot set up a Modbus RTU line: " + std::string(modbus_strerror(errno)));
    modbus_set_slave(line->ctx, unit_id);
    modbus_set_socket(line->ctx, line->fd);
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
        FD_ZERO(&readable);
        FD_SET(listen_fd_, &readable);
        int max_fd = listen_fd_;
        for (const auto &c : connections_) {
            FD_SET(c->fd, &readable);
            max_fd = std::max(max_fd, c->fd);
        }
        for (const auto &l : serial_lines_) {
            FD_SET(l->fd, &readable);
            max_fd = std::max(max_fd, l->fd);
        }
        timeval wait{0, 50000};
        const int ready = select(max_fd + 1, &readable, nullptr, nullptr, &wait);
        if (ready < 0) {
            if (errno == EINTR)
                continue;
            throw std::runtime_error(std::string("select failed: ") + std::strerror(errno));
        }
        if (ready == 0)
            continue;
        if (FD_ISSET(listen_fd_, &readable))
            accept();
        for (auto it = connections_.begin(); it != connections_.end();) {
            if (FD_ISSET((*it)->fd, &readable) && !serve(**it)) {
                ::close((*it)->fd);
                it = connections_.erase(it);
            } else {
                ++it;
            }
        }
        for (const auto &l : serial_lines_)
            if (FD_ISSET(l->fd, &readable))
                serve(*l);
    }
}

void ModbusServer::accept()
{
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0)
        return;
    if (fd >= FD_SETSIZE) {  // select() cannot watch it
        ::close(fd);
        return;
    }
    fcntl(fd, F_SETFD, FD_CLOEXEC);
    auto c = std::make_unique<Connection>();
    c->fd = fd;
    c->ctx = asContext(ctx_);
    connections_.push_back(std::move(c));
}

bool ModbusServer::serve(Connection &connection)
{
    std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
    modbus_set_socket(connection.ctx, connection.fd);
    const int length = modbus_receive(connection.ctx, query);
    if (length <= 0) {
        if (connection.serial) {  // noise, a bad CRC or another unit's request: the line stays
            tcflush(connection.fd, TCIFLUSH);
            return true;
        }
        return length == 0;  // -1: the client went away or sent garbage
    }
    const ServerFaults faults = this->faults();
    ++connection.requests;
    if (faults.drop_after > 0 && connection.requests > faults.drop_after) {
        if (!connection.serial)
            return false;
        // A serial line has no connection to drop: it loses this request's frame.
        connection.requests = 0;
        return true;
    }
    if (faults.delay_ms > 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(faults.delay_ms));
    handle(connection, query, length, faults);
    return true;
}

void ModbusServer::handle(Connection &connection, const std::uint8_t *query, int length, const ServerFaults &faults)
{
    modbus_t *ctx = connection.ctx;
    const int header = modbus_get_header_length(ctx);
    const int unit_id = connection.serial ? connection.unit_id : query[header - 1];
    auto exception = [&](int code) {
        sendReply(connection, faults.corrupt, [&] { modbus_reply_exception(ctx, query, static_cast<unsigned>(code)); });
    };
    if (faults.exception_code > 0)
        return exception(faults.exception_code);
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
    sendReply(connection, faults.corrupt, [&] { modbus_reply(ctx, query, length, u.mapping); });
}

void ModbusServer::sendReply(Connection &connection, bool corrupt, const std::function<void()> &produce)
{
    modbus_t *ctx = connection.ctx;
    if (!corrupt) {
        produce();
        return;
    }
    // The reply is built into a socket pair, then sent garbled: over TCP with its
    // transaction identifier changed (a crossed reply), on a serial line with its CRC
    // broken (line noise).
    int pair[2];
    if (socketpair(AF_UNIX, SOCK_STREAM, 0, pair) != 0)
        return;
    modbus_set_socket(ctx, pair[0]);
    produce();
    std::uint8_t reply[MODBUS_TCP_MAX_ADU_LENGTH];
    const ssize_t n = recv(pair[1], reply, sizeof reply, MSG_DONTWAIT);
    ::close(pair[0]);
    ::close(pair[1]);
    modbus_set_socket(ctx, connection.fd);
    if (n < 2)
        return;
    const ssize_t garbled = connection.serial ? n - 1 : 0;
    reply[garbled] = static_cast<std::uint8_t>(reply[garbled] ^ 0x5A);
    if (connection.serial)
        (void)!::write(connection.fd, reply, static_cast<std::size_t>(n));
    else
        send(connection.fd, reply, static_cast<std::size_t>(n), MSG_NOSIGNAL);
}

} // namespace starbench::hal::modbus
