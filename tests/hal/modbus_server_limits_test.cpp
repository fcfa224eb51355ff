// starbench-simd's Modbus TCP server under clients that hold connections without using
// them: a request trickled a byte at a time, a request cut short, idle clients, more
// clients than the cap. None of them may hold up another client's reads.
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/modbus_link.h"
#include "hal/modbus/modbus_server.h"
#include "modbus_simd_process.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::secondsSince;
using testing_support::SimdProcess;
using SteadyClock = std::chrono::steady_clock;

// Read input registers 0..1 of unit 1, transaction 1: 12 bytes.
const std::vector<std::uint8_t> kReadRequest = {0, 1, 0, 0, 0, 6, 1, 4, 0, 0, 0, 2};

// A raw TCP connection to simd, closed when it goes.
class RawClient {
public:
    explicit RawClient(int port) : fd_(socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0))
    {
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
        EXPECT_EQ(connect(fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    }
    ~RawClient() { ::close(fd_); }
    RawClient(const RawClient &) = delete;
    RawClient &operator=(const RawClient &) = delete;

    void send(const std::uint8_t *bytes, std::size_t n) const
    {
        ASSERT_EQ(::send(fd_, bytes, n, MSG_NOSIGNAL), static_cast<ssize_t>(n));
    }
    // True once the server has closed the connection, waiting at most `within`; bytes
    // that arrive meanwhile are read and kept.
    bool closedWithin(std::chrono::milliseconds within)
    {
        const auto deadline = SteadyClock::now() + within;
        for (;;) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now());
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, static_cast<int>(std::max<long long>(left.count(), 0))) <= 0)
                return false;
            std::uint8_t buffer[256];
            const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
            if (n <= 0)
                return true;
            received_.insert(received_.end(), buffer, buffer + n);
        }
    }
    const std::vector<std::uint8_t> &received() const { return received_; }

private:
    int fd_;
    std::vector<std::uint8_t> received_;
};

// A raw client trickles one read request a byte every 0.3 s (3.3 s in all) while
// pymodbus, a client that is not ours, reads in a loop on another connection.
constexpr const char *kTrickleScript = R"PY(
import json, socket, sys, threading, time
from pymodbus.client import ModbusTcpClient

port = int(sys.argv[1])
request = bytes([0, 1, 0, 0, 0, 6, 1, 4, 0, 0, 0, 2])
state = {"first": None, "last": None, "reply": b""}

def trickle():
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    for i, b in enumerate(request):
        if i:
            time.sleep(0.3)
        s.sendall(bytes([b]))
        if i == 0:
            state["first"] = time.monotonic()
    state["last"] = time.monotonic()
    while len(state["reply"]) < 13:
        chunk = s.recv(64)
        if not chunk:
            break
        state["reply"] += chunk
    s.close()

c = ModbusTcpClient("127.0.0.1", port=port, timeout=10)
assert c.connect(), "cannot connect"
trickler = threading.Thread(target=trickle, daemon=True)
trickler.start()
give_up = time.monotonic() + 20
while state["first"] is None and time.monotonic() < give_up:
    time.sleep(0.005)
reads = 0
slowest = 0.0
while state["last"] is None and time.monotonic() < give_up:
    started = time.monotonic()
    r = c.read_input_registers(0, 2, slave=1)
    slowest = max(slowest, time.monotonic() - started)
    if not r.isError() and state["last"] is None:
        reads += 1  # answered while the trickler was still in the middle of its request
trickler.join(12)
c.close()
print(json.dumps({"reads_during_trickle": reads, "slowest_read_s": slowest,
                  "trickle_s": (state["last"] or 0) - (state["first"] or 0), "trickler_reply": list(state["reply"])}))
)PY";

TEST(ModbusServerLimits, aTricklingClientDoesNotHoldUpAnotherClientsReads)
{
    SimdProcess simd;
    const auto run = testing_support::runProgram({"/usr/bin/python3", "-", std::to_string(simd.port())}, kTrickleScript,
                                                 30s);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const QJsonObject peer =
        QJsonDocument::fromJson(QByteArray::fromStdString(run.output.substr(run.output.rfind('{')))).object();
    ASSERT_FALSE(peer.isEmpty()) << run.output;
    ASSERT_GT(peer["trickle_s"].toDouble(), 3.0) << run.output;
    // While one request took 3.3 s to arrive, the other client was answered again and
    // again (a read takes a few ms; a server that waited on the trickler answers at most
    // one). The bound is loose on purpose: it holds on a loaded machine.
    EXPECT_GE(peer["reads_during_trickle"].toInt(), 20) << run.output;
    // And the trickled request, once whole, was answered: transaction 1, function 4, 4 bytes.
    const QJsonArray reply = peer["trickler_reply"].toArray();
    ASSERT_EQ(reply.size(), 13) << run.output;
    EXPECT_EQ(reply[1].toInt(), 1);
    EXPECT_EQ(reply[7].toInt(), 4);
    EXPECT_EQ(reply[8].toInt(), 4);
}

TEST(ModbusServerLimits, aRequestTrickledPastTheRequestTimeoutIsClosed)
{
    SimdProcess simd({"--request-timeout-ms", "1000"});
    RawClient trickler(simd.port());
    const auto started = SteadyClock::now();
    bool closed = false;
    std::size_t sent = 0;
    // A byte every 0.2 s: each comes well within libmodbus's 0.5 s between bytes, but
    // the whole request would take 2.2 s.
    for (; sent < kReadRequest.size() && !closed; ++sent) {
        trickler.send(&kReadRequest[sent], 1);
        closed = trickler.closedWithin(200ms);
    }
    EXPECT_TRUE(closed || trickler.closedWithin(1s)) << "the trickled request was never cut off";
    EXPECT_LT(sent, kReadRequest.size()) << "closed only after the whole request had arrived";
    EXPECT_GE(secondsSince(started), 0.9);  // not before its deadline
    EXPECT_TRUE(trickler.received().empty());
}

TEST(ModbusServerLimits, anIdleClientIsClosedAfterTheIdleTimeoutWhileAPollingOneStays)
{
    SimdProcess simd({"--idle-timeout-s", "1"});
    auto table = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));  // polls at 20 Hz
    RawClient idle(simd.port());
    const auto started = SteadyClock::now();
    EXPECT_TRUE(idle.closedWithin(5s));
    EXPECT_GE(secondsSince(started), 0.9);
    EXPECT_EQ(table->linkHealth().reconnects, 0u);
    EXPECT_NO_THROW(table->status());
}

TEST(ModbusServerLimits, aClientPastTheCapTakesTheIdlestPlaceOrIsRefused)
{
    {
        SimdProcess simd({"--max-clients", "3"});
        std::vector<std::unique_ptr<RawClient>> idle;
        for (int i = 0; i < 3; ++i)
            idle.push_back(std::make_unique<RawClient>(simd.port()));
        std::this_thread::sleep_for(1200ms);  // idle long enough to make room
        auto table = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));
        EXPECT_NO_THROW(table->status());
        EXPECT_TRUE(idle[0]->closedWithin(2s)) << "the client idle longest keeps its place";
        EXPECT_FALSE(idle[1]->closedWithin(0ms));
        EXPECT_FALSE(idle[2]->closedWithin(0ms));
    }
    {
        // Clients in the middle of a request are not idle: the one past the cap is refused.
        SimdProcess simd({"--max-clients", "2", "--request-timeout-ms", "20000"});
        RawClient busy1(simd.port());
        RawClient busy2(simd.port());
        busy1.send(kReadRequest.data(), 3);
        busy2.send(kReadRequest.data(), 3);
        std::this_thread::sleep_for(1200ms);
        RawClient refused(simd.port());
        const auto started = SteadyClock::now();
        EXPECT_TRUE(refused.closedWithin(3s));
        EXPECT_LT(secondsSince(started), 2.0);
        EXPECT_TRUE(refused.received().empty());
        EXPECT_FALSE(busy1.closedWithin(0ms));
        // The busy ones are still served once their requests are whole.
        busy1.send(kReadRequest.data() + 3, kReadRequest.size() - 3);
        EXPECT_FALSE(busy1.closedWithin(500ms));
        EXPECT_EQ(busy1.received().size(), 13u);
    }
}

TEST(ModbusServerLimits, aSerialLineDropsAFrameCutShortAndIsNotHeldUpByATricklingTcpClient)
{
    SimdProcess simd({"--rtu"});
    {
        // Half a frame on the turntable's line, then nothing: dropped as line noise.
        const int line = ::open(simd.serialDevices().at(1).c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
        ASSERT_GE(line, 0);
        const std::uint8_t half[] = {1, 4, 0};
        ASSERT_EQ(::write(line, half, sizeof half), 3);
        ::close(line);
    }
    std::this_thread::sleep_for(ModbusServer::kRtuFrameSilence + 200ms);
    auto table = makeModbusTurntable(simd.serialLink(1), loadRegisterMap("turntable-sim"));  // polls at 20 Hz
    EXPECT_EQ(table->linkState(), LinkState::Connected);
    const LinkHealth before = table->linkHealth();
    // A TCP client trickles a request over 2.2 s; the serial line's polls go on meanwhile.
    RawClient trickler(simd.port());
    for (const std::uint8_t byte : kReadRequest) {
        trickler.send(&byte, 1);
        std::this_thread::sleep_for(200ms);
    }
    const LinkHealth after = table->linkHealth();
    // 20 Hz for 2.4 s is 48 polls; a loop held up by the trickler answers none of them
    // in time. The bounds leave room for a loaded machine.
    EXPECT_GE(after.polls - before.polls, 20u);
    EXPECT_LE(after.failures - before.failures, 2u) << after.last_error;
    EXPECT_FALSE(trickler.closedWithin(300ms));
    EXPECT_EQ(trickler.received().size(), 13u);
}

} // namespace
} // namespace starbench::hal::modbus
