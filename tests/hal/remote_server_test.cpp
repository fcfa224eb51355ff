// SensorServer in this process on a simulated sensor, fed requests and garbage on a raw
// socket: it answers, closes where the framing is lost, and serves the next client.
#include "hal/remote/sensor_dispatch.h"
#include "hal/remote/sensor_payloads.h"
#include "hal/remote/sensor_server.h"
#include "hal/sim/sim_devices.h"
#include "remote_protocol_support.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <optional>
#include <sys/socket.h>
#include <unistd.h>

namespace starbench::hal::remote {
namespace {

// A SensorServer in this process on a simulated sensor (virtual clock).
class ServedSensor : public testing::Test {
protected:
    ServedSensor()
    {
        sim::SimConfig config;
        config.clock = sim::ClockMode::Virtual;
        world_ = std::make_shared<sim::SimWorld>(config);
        server_ = std::make_unique<SensorServer>("127.0.0.1", 0, [this] {
            return SensorServer::Served{std::make_shared<sim::SimStarSensor>(world_),
                                        std::make_shared<sim::SimClockDevice>(world_)};
        });
    }

    int rawConnect() const
    {
        const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(server_->port()));
        inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
        EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
        return fd;
    }

    // One reply (header and payload) from `fd`, or nothing within a second.
    static std::optional<std::pair<MessageHeader, Bytes>> readReply(int fd)
    {
        std::uint8_t head[kHeaderBytes];
        const auto deadline = SteadyClock::now() + std::chrono::seconds(1);
        if (!recvExact(fd, head, sizeof head, deadline).ok())
            return std::nullopt;
        const MessageHeader h = readHeader(head);
        Bytes payload(h.payload_length);
        if (!recvExact(fd, payload.data(), payload.size(), deadline).ok())
            return std::nullopt;
        return std::make_pair(h, payload);
    }

    static void sendBytes(int fd, const Bytes &bytes)
    {
        ASSERT_TRUE(sendAll(fd, bytes.data(), bytes.size(), SteadyClock::now() + std::chrono::seconds(1)).ok());
    }

    // Sends `bytes` and expects an Error reply with `code`; returns its text.
    static std::string expectError(int fd, const Bytes &bytes, ErrorCode code)
    {
        sendBytes(fd, bytes);
        const auto reply = readReply(fd);
        if (!reply) {
            ADD_FAILURE() << "no reply";
            return {};
        }
        EXPECT_EQ(reply->first.type, static_cast<std::uint16_t>(MessageType::Error));
        const ErrorReply e = decodeError(reply->second);
        EXPECT_EQ(static_cast<int>(e.code), static_cast<int>(code)) << e.text;
        return e.text;
    }

    static bool closedByPeer(int fd)
    {
        std::uint8_t byte = 0;
        return recvExact(fd, &byte, 1, SteadyClock::now() + std::chrono::seconds(1)).status == IoStatus::Closed;
    }

    std::shared_ptr<sim::SimWorld> world_;
    std::unique_ptr<SensorServer> server_;
};

TEST_F(ServedSensor, answersRequestsAndCarriesDeviceFaultsAsText)
{
    const int fd = rawConnect();
    sendBytes(fd, encodeMessage(MessageType::GetExposure, 5, {}));
    auto reply = readReply(fd);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->first.request_id, 5u);
    EXPECT_EQ(reply->first.type, static_cast<std::uint16_t>(MessageType::Number));
    EXPECT_EQ(decodeNumber(reply->second, "Number"), world_->exposureMs());
    EXPECT_CONTAINS(expectError(fd, encodeMessage(MessageType::SetExposure, 6, encodeNumber(-1.0)), ErrorCode::DeviceFault),
                    "exposure");
    EXPECT_CONTAINS(expectError(fd, encodeMessage(MessageType::CaptureWindow, 7, encodeWindow({99999, 0, 8, 8})),
                                ErrorCode::DeviceFault),
                    "does not overlap the detector");
    ::close(fd);
}

TEST_F(ServedSensor, badPayloadsVersionsAndTypesAreRefusedAndTheConnectionGoesOn)
{
    const int fd = rawConnect();
    EXPECT_CONTAINS(expectError(fd, encodeMessage(MessageType::SetExposure, 1, Bytes(3)), ErrorCode::Malformed),
                    "SetExposure payload of 3 bytes");
    EXPECT_CONTAINS(expectError(fd, encodeMessage(MessageType::GetInfo, 2, Bytes(1)), ErrorCode::Malformed),
                    "GetInfo payload of 1 bytes: 1 unexpected bytes");
    EXPECT_CONTAINS(expectError(fd, encodeMessage(static_cast<MessageType>(0x42), 3, {}), ErrorCode::UnknownType),
                    "type 0x0042 is not a request");
    EXPECT_CONTAINS(expectError(fd, encodeMessage(MessageType::Frame, 4, {}), ErrorCode::UnknownType),
                    "Frame is not a request");
    Bytes v2 = encodeMessage(MessageType::SetGain, 5, encodeNumber(2.0));
    v2[4] = 2;
    EXPECT_CONTAINS(expectError(fd, v2, ErrorCode::UnsupportedVersion), "protocol version 2 is not supported");
    EXPECT_NE(world_->gainEPerAdu(), 2.0);  // the other version's request was not carried out
    sendBytes(fd, encodeMessage(MessageType::GetTemperature, 6, {}));
    const auto reply = readReply(fd);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->first.type, static_cast<std::uint16_t>(MessageType::Number));
    ::close(fd);
}

TEST_F(ServedSensor, garbageAndOversizedMessagesAreAnsweredThenClosedAndTheServerLivesOn)
{
    int fd = rawConnect();
    EXPECT_CONTAINS(expectError(fd, Bytes{'G', 'E', 'T', ' ', '/', ' ', 'H', 'T', 'T', 'P', '/', '1', '.', '1', '\r', '\n'},
                                ErrorCode::BadMagic),
                    "bad magic");
    EXPECT_TRUE(closedByPeer(fd));
    ::close(fd);

    fd = rawConnect();
    Bytes oversized = encodeMessage(MessageType::SetExposure, 9, encodeNumber(1.0));
    oversized[12] = 0x00;
    oversized[13] = 0x00;
    oversized[14] = 0x00;
    oversized[15] = 0x40;  // a gigabyte announced
    EXPECT_CONTAINS(expectError(fd, oversized, ErrorCode::TooLarge), "exceeds the limit of 64");
    EXPECT_TRUE(closedByPeer(fd));
    ::close(fd);

    // A message cut short by a client that goes away.
    fd = rawConnect();
    const Bytes whole = encodeMessage(MessageType::SetExposure, 10, encodeNumber(1.0));
    sendBytes(fd, Bytes(whole.begin(), whole.begin() + 20));
    ::close(fd);

    RemoteStarSensor sensor(linkTo(server_->port()));
    EXPECT_EQ(sensor.info().width_px, world_->config().optics.width_px);
}

TEST_F(ServedSensor, theClientCarriesTimestampsOverToItsBenchClock)
{
    auto bench_clock = std::make_shared<sim::SimClockDevice>(std::make_shared<sim::SimWorld>(world_->config()));
    bench_clock->sleepFor(1000.0);  // the bench's clock is 1000 s ahead of the sensor's
    RemoteSensorConfig link = linkTo(server_->port());
    link.clock = bench_clock;
    RemoteStarSensor sensor(link);
    const Frame f = sensor.captureWindow({0, 0, 8, 8});
    // Both clocks are virtual: mid-exposure is exactly half an exposure before the reply.
    EXPECT_NEAR(f.timestamp_s, bench_clock->nowS() - 0.5e-3 * world_->exposureMs(), 1e-9);
    RemoteStarSensor unclocked(linkTo(server_->port()));
    const Frame g = unclocked.captureWindow({0, 0, 8, 8});
    EXPECT_LT(g.timestamp_s, 100.0);
    EXPECT_LE(g.timestamp_s, world_->nowS());
}

} // namespace
} // namespace starbench::hal::remote
