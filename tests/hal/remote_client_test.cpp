// RemoteStarSensor against servers that are not there, stay silent or break the
// protocol: every failure is a DeviceFault naming the sensor's address and what was wrong.
#include "hal/api/device_fault.h"
#include "hal/remote/sensor_payloads.h"
#include "remote_protocol_support.h"

#include <arpa/inet.h>
#include <atomic>
#include <functional>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::remote {
namespace {

// A server that answers each connection with `reply(fd)`.
class FakeServer {
public:
    explicit FakeServer(std::function<void(int)> reply) : reply_(std::move(reply))
    {
        listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
        bind(listener_, reinterpret_cast<sockaddr *>(&addr), sizeof addr);
        listen(listener_, 4);
        socklen_t size = sizeof addr;
        getsockname(listener_, reinterpret_cast<sockaddr *>(&addr), &size);
        port_ = ntohs(addr.sin_port);
        thread_ = std::thread([this] {
            while (!stop_) {
                pollfd p{listener_, POLLIN, 0};
                if (poll(&p, 1, 50) <= 0)
                    continue;
                const int fd = accept(listener_, nullptr, nullptr);
                if (fd >= 0) {
                    reply_(fd);
                    ::close(fd);
                }
            }
        });
    }
    ~FakeServer()
    {
        stop_ = true;
        thread_.join();
        ::close(listener_);
    }
    int port() const { return port_; }

private:
    std::function<void(int)> reply_;
    int listener_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// Reads one request from `fd` and answers it with `reply(header)`.
void answerOnce(int fd, const std::function<Bytes(const MessageHeader &)> &reply)
{
    std::uint8_t head[kHeaderBytes];
    if (!recvExact(fd, head, sizeof head, SteadyClock::now() + std::chrono::seconds(2)).ok())
        return;
    const MessageHeader h = readHeader(head);
    Bytes payload(h.payload_length);
    recvExact(fd, payload.data(), payload.size(), SteadyClock::now() + std::chrono::seconds(2));
    const Bytes r = reply(h);
    sendAll(fd, r.data(), r.size(), SteadyClock::now() + std::chrono::seconds(2));
}

std::string faultOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const DeviceFault &e) {
        return e.what();
    }
    ADD_FAILURE() << "no DeviceFault";
    return {};
}

RemoteSensorConfig quickLink(int port)
{
    RemoteSensorConfig c = linkTo(port);
    c.connect_timeout = std::chrono::milliseconds(500);
    c.response_timeout = std::chrono::milliseconds(300);
    return c;
}

TEST(RemoteStarSensorLink, aSensorThatIsNotThereIsADeviceFaultNamingItsAddress)
{
    int port = 0;
    {
        FakeServer gone([](int) {});
        port = gone.port();
    }
    const std::string why = faultOf([&] { RemoteStarSensor sensor(quickLink(port)); });
    EXPECT_CONTAINS(why, "star sensor at 127.0.0.1:" + std::to_string(port) + ": cannot connect");
    EXPECT_CONTAINS(why, "refused");
    EXPECT_THROW(RemoteStarSensor(quickLink(0)), std::invalid_argument);
}

TEST(RemoteStarSensorLink, aSilentServerTimesOutWithoutHanging)
{
    FakeServer silent([](int fd) {
        std::uint8_t sink[64];
        recvExact(fd, sink, sizeof sink, SteadyClock::now() + std::chrono::seconds(1));
    });
    const auto start = SteadyClock::now();
    const std::string why = faultOf([&] { RemoteStarSensor sensor(quickLink(silent.port())); });
    const auto took = SteadyClock::now() - start;
    EXPECT_CONTAINS(why, "star sensor at 127.0.0.1:" + std::to_string(silent.port()) + ": GetExposure: no reply within 300 ms");
    EXPECT_LT(took, std::chrono::milliseconds(900));
}

TEST(RemoteStarSensorLink, repliesThatBreakTheProtocolAreNamed)
{
    FakeServer garbage([](int fd) { answerOnce(fd, [](const MessageHeader &) { return Bytes(16, 0xAB); }); });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(garbage.port())); }), "bad reply: bad magic 0xABABABAB");

    FakeServer future([](int fd) {
        answerOnce(fd, [](const MessageHeader &h) {
            Bytes r = encodeMessage(MessageType::Number, h.request_id, encodeNumber(1.0));
            r[4] = 9;
            return r;
        });
    });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(future.port())); }),
                    "protocol version 9 is not supported");

    FakeServer crossed([](int fd) {
        answerOnce(fd, [](const MessageHeader &h) {
            return encodeMessage(MessageType::Number, h.request_id + 1, encodeNumber(1.0));
        });
    });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(crossed.port())); }), "bad reply: request id");

    FakeServer wrong_type([](int fd) {
        answerOnce(fd, [](const MessageHeader &h) { return encodeMessage(MessageType::Ok, h.request_id, {}); });
    });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(wrong_type.port())); }),
                    "GetExposure: bad reply: Ok, expected Number");

    FakeServer huge([](int fd) {
        answerOnce(fd, [](const MessageHeader &h) {
            Bytes r = encodeMessage(MessageType::Number, h.request_id, {});
            r[15] = 0x7F;  // two gigabytes announced
            return r;
        });
    });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(huge.port())); }), "exceeds the limit");

    FakeServer cut([](int fd) {
        answerOnce(fd, [](const MessageHeader &h) {
            Bytes r = encodeMessage(MessageType::Number, h.request_id, encodeNumber(1.0));
            r.resize(r.size() - 3);
            return r;
        });
    });
    EXPECT_CONTAINS(faultOf([&] { RemoteStarSensor sensor(quickLink(cut.port())); }), "reply cut short");
}

} // namespace
} // namespace starbench::hal::remote