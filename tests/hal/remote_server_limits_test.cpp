// SensorServer under clients that hold connections without using them: more idle
// clients than the cap, clients busy in the middle of a message, a header cut short,
// a client idle past the idle timeout (and RemoteStarSensor carrying on after it).
#include "hal/remote/sensor_payloads.h"
#include "hal/remote/sensor_server.h"
#include "hal/sim/sim_devices.h"
#include "remote_protocol_support.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <optional>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::remote {
namespace {

using namespace std::chrono_literals;

// A raw connection to the server, closed when it goes.
class RawClient {
public:
    explicit RawClient(int port) : socket_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0))
    {
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
        EXPECT_EQ(connect(socket_.fd(), reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    }
    void send(const Bytes &bytes) const
    {
        ASSERT_TRUE(sendAll(socket_.fd(), bytes.data(), bytes.size(), SteadyClock::now() + 1s).ok());
    }
    // The next message within `within`, or nothing.
    std::optional<std::pair<MessageHeader, Bytes>> reply(std::chrono::milliseconds within) const
    {
        std::uint8_t head[kHeaderBytes];
        const auto deadline = SteadyClock::now() + within;
        if (!recvExact(socket_.fd(), head, sizeof head, deadline).ok())
            return std::nullopt;
        const MessageHeader h = readHeader(head);
        Bytes payload(h.payload_length);
        if (!recvExact(socket_.fd(), payload.data(), payload.size(), deadline).ok())
            return std::nullopt;
        return std::make_pair(h, payload);
    }
    // The Error a reply carries; fails the test when the reply is not one.
    ErrorReply error(std::chrono::milliseconds within) const
    {
        const auto r = reply(within);
        if (!r || r->first.type != static_cast<std::uint16_t>(MessageType::Error)) {
            ADD_FAILURE() << (r ? "a reply that is not an Error" : "no reply");
            return {};
        }
        return decodeError(r->second);
    }
    bool closedWithin(std::chrono::milliseconds within) const
    {
        std::uint8_t byte = 0;
        return recvExact(socket_.fd(), &byte, 1, SteadyClock::now() + within).status == IoStatus::Closed;
    }
    bool stillOpen() const
    {
        std::uint8_t byte = 0;
        return recvExact(socket_.fd(), &byte, 1, SteadyClock::now() + 50ms).status == IoStatus::Timeout;
    }
    // A GetInfo request answered with Info within two seconds.
    bool served() const
    {
        send(encodeMessage(MessageType::GetInfo, 42, {}));
        const auto r = reply(2s);
        return r && r->first.type == static_cast<std::uint16_t>(MessageType::Info) && r->first.request_id == 42;
    }

private:
    Socket socket_;
};

// A SensorServer in this process on a simulated sensor (virtual clock).
class LimitedServer : public testing::Test {
protected:
    void start(SensorServerLimits limits = {})
    {
        sim::SimConfig config;
        config.clock = sim::ClockMode::Virtual;
        world_ = std::make_shared<sim::SimWorld>(config);
        server_ = std::make_unique<SensorServer>(
            "127.0.0.1", 0,
            [this] {
                return SensorServer::Served{std::make_shared<sim::SimStarSensor>(world_),
                                            std::make_shared<sim::SimClockDevice>(world_)};
            },
            limits);
    }
    std::shared_ptr<sim::SimWorld> world_;
    std::unique_ptr<SensorServer> server_;
};

TEST_F(LimitedServer, idleClientsAtTheCapMakeRoomForNewOnes)
{
    start();  // at most 16 clients
    std::vector<std::unique_ptr<RawClient>> idle;
    for (int i = 0; i < 16; ++i)
        idle.push_back(std::make_unique<RawClient>(server_->port()));
    ASSERT_TRUE(idle.back()->served());  // all 16 are in
    std::this_thread::sleep_for(SensorServerLimits::kEvictableIdle + 300ms);
    // Two more, each in the place of one idle since the start.
    const RawClient newcomer(server_->port());
    EXPECT_TRUE(newcomer.served());
    const RawClient another(server_->port());
    EXPECT_TRUE(another.served());
    int displaced = 0;
    for (int i = 0; i < 15; ++i)
        displaced += idle[static_cast<std::size_t>(i)]->closedWithin(100ms) ? 1 : 0;
    EXPECT_EQ(displaced, 2);
    EXPECT_TRUE(idle[15]->stillOpen()) << "the client used last lost its place";
    EXPECT_LE(server_->connectionCount(), 16);
}

TEST_F(LimitedServer, clientsBusyInAMessageAtTheCapRefuseTheNextCleanly)
{
    start({std::chrono::milliseconds(60000), std::chrono::milliseconds(20000), 4});
    std::vector<std::unique_ptr<RawClient>> busy;
    const Bytes message = encodeMessage(MessageType::GetInfo, 1, {});
    const Bytes half_header(message.begin(), message.begin() + 8);
    for (int i = 0; i < 4; ++i) {
        busy.push_back(std::make_unique<RawClient>(server_->port()));
        busy.back()->send(half_header);
    }
    std::this_thread::sleep_for(SensorServerLimits::kEvictableIdle + 300ms);
    const RawClient refused(server_->port());
    const ErrorReply e = refused.error(2s);
    EXPECT_EQ(e.code, ErrorCode::ServerFailure);
    EXPECT_CONTAINS(e.text, "too many clients (at most 4)");
    EXPECT_TRUE(refused.closedWithin(2s));
    EXPECT_TRUE(busy[0]->stillOpen());
}

TEST_F(LimitedServer, aHeaderCutShortIsAnsweredAndClosedAfterTheRequestTimeout)
{
    start({std::chrono::milliseconds(60000), std::chrono::milliseconds(300), 16});
    const RawClient stalled(server_->port());
    const Bytes message = encodeMessage(MessageType::GetInfo, 9, {});
    stalled.send(Bytes(message.begin(), message.begin() + 5));
    const auto sent = SteadyClock::now();
    const ErrorReply e = stalled.error(5s);
    const double waited_s = std::chrono::duration<double>(SteadyClock::now() - sent).count();
    EXPECT_EQ(e.code, ErrorCode::Malformed);
    EXPECT_CONTAINS(e.text, "header cut short: fewer than 16 bytes within 300 ms");
    EXPECT_GE(waited_s, 0.25);
    EXPECT_TRUE(stalled.closedWithin(2s));
    // The server goes on serving.
    EXPECT_TRUE(RawClient(server_->port()).served());
}

TEST_F(LimitedServer, anIdleClientIsClosedAfterTheIdleTimeoutAndTheRemoteSensorCarriesOn)
{
    start({std::chrono::milliseconds(300), std::chrono::milliseconds(5000), 16});
    const RawClient idle(server_->port());
    EXPECT_TRUE(idle.closedWithin(5s));

    auto sensor = makeRemoteStarSensor(linkTo(server_->port()));
    EXPECT_NO_THROW(sensor->temperatureC());
    const int reconnects = sensor->reconnects();
    std::this_thread::sleep_for(800ms);  // the server closes its connection meanwhile
    // Nothing was asked on the closed connection: the next call opens a new one.
    EXPECT_NO_THROW(sensor->temperatureC());
    EXPECT_EQ(sensor->reconnects(), reconnects + 1);
}

} // namespace
} // namespace starbench::hal::remote
