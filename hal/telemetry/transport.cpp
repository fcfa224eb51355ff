#include "hal/telemetry/transport.h"
#include "hal/api/device_fault.h"

#include "core/json/json_reader.h"


#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

namespace starbench::hal::telemetry {
namespace {

[[noreturn]] void unreachable(const std::string &what, const std::string &why)
{
    throw DeviceFault("telemetry link " + what + ": " + why, DeviceFaultKind::Unreachable);
}

std::string errnoText() { return std::strerror(errno); }

speed_t speedOf(int baud)
{
    switch (baud) {
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 4000000: return B4000000;
    default: return 0;
    }
}

bool resolve(const std::string &host, int port, sockaddr_in &out)
{
    std::memset(&out, 0, sizeof out);
    out.sin_family = AF_INET;
    out.sin_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET, host.c_str(), &out.sin_addr) == 1)
        return true;
    addrinfo hints{};
    hints.ai_family = AF_INET;
    addrinfo *res = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res)
        return false;
    out.sin_addr = reinterpret_cast<sockaddr_in *>(res->ai_addr)->sin_addr;
    freeaddrinfo(res);
    return true;
}

// A descriptor and the event that wakes a reader for shutdown.
class FdTransport : public Transport {
public:
    FdTransport(int fd, std::string what) : fd_(fd), what_(std::move(what))
    {
        wake_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    }
    ~FdTransport() override
    {
        if (fd_ >= 0)
            ::close(fd_);
        if (wake_ >= 0)
            ::close(wake_);
    }
    std::size_t read(std::uint8_t *data, std::size_t size, std::chrono::milliseconds timeout) override
    {
        pollfd p[2] = {{fd_, POLLIN, 0}, {wake_, POLLIN, 0}};
        const int n = ::poll(p, 2, static_cast<int>(timeout.count()));
        if (n < 0 && errno == EINTR)
            return 0;
        if (n < 0)
            unreachable(what_, "poll failed: " + errnoText());
        if (p[1].revents)
            unreachable(what_, "closed");
        if (n == 0)
            return 0;
        if (p[0].revents & POLLIN) {
            const ssize_t got = receive(data, size);
            if (got > 0)
                return static_cast<std::size_t>(got);
            if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
                return 0;
            unreachable(what_, got == 0 ? "closed by the other end" : "read failed: " + errnoText());
        }
        if (p[0].revents & (POLLHUP | POLLERR | POLLNVAL))
            unreachable(what_, "closed by the other end (hang-up)");
        return 0;
    }
    void write(const std::uint8_t *data, std::size_t size) override
    {
        std::lock_guard lock(write_mutex_);
        std::size_t done = 0;
        int waits = 0;
        while (done < size) {
            const ssize_t n = send(data + done, size - done);
            if (n > 0) {
                done += static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && waits++ < 20) {
                pollfd p{fd_, POLLOUT, 0};
                ::poll(&p, 1, 50);
                continue;
            }
            unreachable(what_, "write failed: " + errnoText());
        }
    }
    void shutdown() override
    {
        const std::uint64_t one = 1;
        [[maybe_unused]] const auto n = ::write(wake_, &one, sizeof one);
    }
    std::string describe() const override { return what_; }

protected:
    virtual ssize_t receive(std::uint8_t *data, std::size_t size) { return ::read(fd_, data, size); }
    virtual ssize_t send(const std::uint8_t *data, std::size_t size) { return ::write(fd_, data, size); }
    int fd_ = -1;
    int wake_ = -1;
    std::string what_;
    std::mutex write_mutex_;
};

class UdpTransport : public FdTransport {
public:
    UdpTransport(int fd, std::string what, std::optional<sockaddr_in> peer) : FdTransport(fd, std::move(what)), peer_(peer) {}

protected:
    ssize_t receive(std::uint8_t *data, std::size_t size) override
    {
        sockaddr_in from{};
        socklen_t len = sizeof from;
        const ssize_t n = ::recvfrom(fd_, data, size, 0, reinterpret_cast<sockaddr *>(&from), &len);
        if (n >= 0) {
            std::lock_guard lock(sender_mutex_);
            last_sender_ = from;
            heard_.notify_all();
        }
        if (n == 0) {  // an empty datagram is not a closed link
            errno = EAGAIN;
            return -1;
        }
        return n;
    }
    ssize_t send(const std::uint8_t *data, std::size_t size) override
    {
        std::optional<sockaddr_in> to = peer_;
        if (!to) {  // no peer configured: to the sensor once it has been heard (bounded wait)
            std::unique_lock lock(sender_mutex_);
            heard_.wait_for(lock, std::chrono::seconds(2), [&] { return last_sender_.has_value(); });
            to = last_sender_;
        }
        if (!to) {
            errno = EDESTADDRREQ;
            return -1;
        }
        return ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr *>(&*to), sizeof *to);
    }

private:
    std::optional<sockaddr_in> peer_;
    std::mutex sender_mutex_;
    std::condition_variable heard_;
    std::optional<sockaddr_in> last_sender_;
};

} // namespace

std::string TransportConfig::describe() const
{
    switch (kind) {
    case Kind::Serial:
        return "serial " + device + " " + std::to_string(baud) + " " + std::to_string(data_bits) + parity +
               std::to_string(stop_bits);
    case Kind::Udp: return "udp " + bind_address + ":" + std::to_string(port);
    case Kind::Tcp: return "tcp " + address + ":" + std::to_string(port);
    }
    return "?";
}

TransportConfig parseTransport(const QJsonObject &object, const std::string &source, const std::string &path)
{
    using json::Range;
    json::JsonObjectReader r(object, source, path);
    TransportConfig c;
    const std::string kind = r.string("kind", true);
    if (kind == "serial") {
        r.refuseUnknown({"kind", "device", "baud", "parity", "data_bits", "stop_bits"});
        c.kind = TransportConfig::Kind::Serial;
        c.device = r.string("device", true);
        c.baud = r.optionalInteger("baud", Range::between(1, 4000000)).value_or(c.baud);
        if (speedOf(c.baud) == 0)
            r.fail("baud", "a standard rate (1200 .. 4000000, e.g. 9600, 115200, 921600)", std::to_string(c.baud));
        const std::string parity = r.optionalString("parity", true).value_or("N");
        if (parity != "N" && parity != "E" && parity != "O")
            r.fail("parity", "\"N\", \"E\" or \"O\"", "\"" + parity + "\"");
        c.parity = parity[0];
        c.data_bits = r.optionalInteger("data_bits", Range::between(5, 8)).value_or(8);
        c.stop_bits = r.optionalInteger("stop_bits", Range::between(1, 2)).value_or(1);
    } else if (kind == "udp") {
        r.refuseUnknown({"kind", "port", "bind", "peer"});
        c.kind = TransportConfig::Kind::Udp;
        c.port = r.integer("port", Range::between(1, 65535));
        if (const std::optional<std::string> bind = r.optionalString("bind", true))
            c.bind_address = *bind;
        if (const std::optional<std::string> peer = r.optionalString("peer", true)) {
            const auto colon = peer->rfind(':');
            bool ok = false;
            const int port = colon == std::string::npos ? 0 : QString::fromStdString(peer->substr(colon + 1)).toInt(&ok);
            if (!ok || port < 1 || port > 65535 || colon == 0)
                r.fail("peer", "\"host:port\"", "\"" + *peer + "\"");
            c.peer_address = peer->substr(0, colon);
            c.peer_port = port;
        }
    } else if (kind == "tcp") {
        r.refuseUnknown({"kind", "address", "port"});
        c.kind = TransportConfig::Kind::Tcp;
        c.address = r.string("address", true);
        c.port = r.integer("port", Range::between(1, 65535));
    } else {
        r.fail("kind", "\"serial\", \"udp\" or \"tcp\"", "\"" + kind + "\"");
    }
    return c;
}

std::unique_ptr<Transport> openTransport(const TransportConfig &c)
{
    const std::string what = c.describe();
    switch (c.kind) {
    case TransportConfig::Kind::Serial: {
        const int fd = ::open(c.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0)
            unreachable(what, "cannot open: " + errnoText());
        termios t{};
        if (::tcgetattr(fd, &t) != 0) {
            const std::string why = errnoText();
            ::close(fd);
            unreachable(what, "not a serial port: " + why);
        }
        ::cfmakeraw(&t);
        ::cfsetispeed(&t, speedOf(c.baud));
        ::cfsetospeed(&t, speedOf(c.baud));
        t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
        t.c_cflag |= CLOCAL | CREAD;
        t.c_cflag |= c.data_bits == 5 ? CS5 : c.data_bits == 6 ? CS6 : c.data_bits == 7 ? CS7 : CS8;
        if (c.parity != 'N')
            t.c_cflag |= PARENB | (c.parity == 'O' ? PARODD : 0);
        if (c.stop_bits == 2)
            t.c_cflag |= CSTOPB;
        t.c_cc[VMIN] = 0;
        t.c_cc[VTIME] = 0;
        if (::tcsetattr(fd, TCSANOW, &t) != 0) {
            const std::string why = errnoText();
            ::close(fd);
            unreachable(what, "cannot set the line: " + why);
        }
        ::tcflush(fd, TCIFLUSH);  // what waited in the line before the port was opened is old
        return std::make_unique<FdTransport>(fd, what);
    }
    case TransportConfig::Kind::Udp: {
        sockaddr_in local{};
        if (!resolve(c.bind_address, c.port, local))
            unreachable(what, "unknown bind address");
        std::optional<sockaddr_in> peer;
        if (!c.peer_address.empty()) {
            sockaddr_in p{};
            if (!resolve(c.peer_address, c.peer_port, p))
                unreachable(what, "unknown peer " + c.peer_address);
            peer = p;
        }
        const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        if (fd < 0)
            unreachable(what, "no socket: " + errnoText());
        const int one = 1;
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        const int buffer = 1 << 20;
        ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
        if (::bind(fd, reinterpret_cast<sockaddr *>(&local), sizeof local) != 0) {
            const std::string why = errnoText();
            ::close(fd);
            unreachable(what, "cannot bind: " + why);
        }
        return std::make_unique<UdpTransport>(fd, what, peer);
    }
    case TransportConfig::Kind::Tcp: {
        sockaddr_in remote{};
        if (!resolve(c.address, c.port, remote))
            unreachable(what, "unknown address");
        const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        if (fd < 0)
            unreachable(what, "no socket: " + errnoText());
        if (::connect(fd, reinterpret_cast<sockaddr *>(&remote), sizeof remote) != 0 && errno != EINPROGRESS) {
            const std::string why = errnoText();
            ::close(fd);
            unreachable(what, "cannot connect: " + why);
        }
        pollfd p{fd, POLLOUT, 0};
        int error = 0;
        socklen_t len = sizeof error;
        if (::poll(&p, 1, 3000) != 1 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len) != 0 || error != 0) {
            ::close(fd);
            unreachable(what, std::string("cannot connect: ") + (error ? std::strerror(error) : "timed out"));
        }
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        return std::make_unique<FdTransport>(fd, what);
    }
    }
    unreachable(what, "unknown kind");
}

} // namespace starbench::hal::telemetry
