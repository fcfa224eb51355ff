// starbench-simd as a process: its command line, its exit codes, its control port, and
// several clients at once.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <arpa/inet.h>
#include <csignal>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::runSimd;
using testing_support::SimdProcess;

TEST(Simd, aPortInUseIsAClearErrorWithExitCode2)
{
    SimdProcess first;
    const auto second = runSimd({"--port", std::to_string(first.port())}, 5s);
    EXPECT_EQ(second.exit_code, 2);
    EXPECT_CONTAINS(second.output, "starbench-simd: cannot listen on 127.0.0.1:" + std::to_string(first.port())
                                       + ": Address already in use");
}

TEST(Simd, badOptionsExitWithCode2AndSayWhy)
{
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--port", "70000"}, "--port must be an integer 0..65535, got \"70000\""},
        {{"--fault", "explode"}, "unknown fault \"explode\""},
        {{"--fault", "exception=12"}, "fault exception (a Modbus exception code, 0: off) must be an integer 0..11"},
        {{"--frobnicate"}, "unknown option \"--frobnicate\""},
        {{"--port", "0", "--address", "localhost"}, "cannot listen on localhost: not an IPv4 address"},
        {{"--port", "0", "--profile", "nope"}, "unknown profile \"nope\""},
        {{"--port", "0", "--set", "turntable.max_speed_deg_s=-1"}, "turntable.max_speed_deg_s"},
        {{"--turntable-unit", "2"}, "three different unit identifiers"},
        {{"--max-clients", "0"}, "--max-clients must be an integer 1..256, got \"0\""},
        {{"--request-timeout-ms", "0"}, "--request-timeout-ms must be an integer 1..600000"},
        {{"--idle-timeout-s", "-1"}, "--idle-timeout-s must be an integer 0..86400"},
    };
    for (const auto &[args, message] : cases) {
        const auto r = runSimd(args, 5s);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_CONTAINS(r.output, message);
    }
    const auto help = runSimd({"--help"}, 5s);
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_CONTAINS(help.output, "usage: starbench-simd");
}

TEST(Simd, stopsCleanlyOnSigtermAndSigint)
{
    for (int signal_number : {SIGTERM, SIGINT}) {
        SimdProcess simd({"--fault", "delay-ms=20", "--fault", "corrupt"});
        EXPECT_CONTAINS(simd.output(), "faults: delay-ms=20 exception=0 drop-after=0 corrupt=1 freeze-turntable=0");
        EXPECT_EQ(simd.stop(signal_number), 0);
        EXPECT_CONTAINS(simd.output(), "starbench-simd: stopped");
    }
}

TEST(Simd, theControlPortTakesFaultsAndSaysWhatIsWrong)
{
    SimdProcess simd;
    EXPECT_EQ(simd.control("status"), "ok delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
    EXPECT_EQ(simd.control("fault drop-after=5"), "ok delay-ms=0 exception=0 drop-after=5 corrupt=0 freeze-turntable=0");
    EXPECT_EQ(simd.control("fault none"), "ok delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
    EXPECT_CONTAINS(simd.control("fault delay-ms=soon"), "error: fault delay-ms must be an integer 0..60000");
    EXPECT_CONTAINS(simd.control("fault"), "error: unknown fault \"\"");
    EXPECT_CONTAINS(simd.control("sim optics.width_px=64"), "error: sim takes a fault-mode key");
    EXPECT_CONTAINS(simd.control("sim faults.lamp_failure=maybe"), "error: ");
    EXPECT_CONTAINS(simd.control("launch"), "error: unknown command \"launch\"");
    EXPECT_EQ(simd.control("reset"), "ok");
}

TEST(Simd, servesSeveralClientsAtOnce)
{
    SimdProcess simd;
    auto mover = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));
    auto watcher = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));
    auto star = makeModbusStarSimulator(simd.link(2), loadRegisterMap("star-simulator-sim"));
    auto lab = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("environment-sim"), makeRealTimeClock());
    const std::uint64_t polls_before = watcher->linkHealth().polls;
    mover->moveTo({0.3, 0.2});
    ASSERT_TRUE(mover->waitUntilStopped(5s));
    // The other client sees the same table once its own poll has come round.
    ASSERT_TRUE(watcher->waitUntilStopped(5s));
    EXPECT_NEAR(watcher->status().position.rotation_deg, 0.3, 0.001);
    EXPECT_NEAR(watcher->status().position.tilt_deg, 0.2, 0.001);
    EXPECT_GT(watcher->linkHealth().polls, polls_before);
    star->setMagnitude(4.0);
    EXPECT_DOUBLE_EQ(star->magnitude(), 4.0);
    EXPECT_GT(lab->read().pressure_hpa, 100.0);
    // A unit the server does not serve answers with the gateway exception.
    EXPECT_THROW(makeModbusTurntable(simd.link(9), loadRegisterMap("turntable-sim")), DeviceFault);
}

// A raw connection to simd's control port, closed when it goes.
class ControlConnection {
public:
    explicit ControlConnection(int port) : fd_(socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0))
    {
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
        EXPECT_EQ(connect(fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    }
    ~ControlConnection() { ::close(fd_); }
    ControlConnection(const ControlConnection &) = delete;
    ControlConnection &operator=(const ControlConnection &) = delete;
    void send(const std::string &text) const { ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL); }
    // What arrives until the server closes the connection, at most `within`.
    std::string readUntilClosed(std::chrono::milliseconds within, bool &closed) const
    {
        std::string got;
        closed = false;
        const auto deadline = std::chrono::steady_clock::now() + within;
        while (!closed && std::chrono::steady_clock::now() < deadline) {
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 50) <= 0)
                continue;
            char buffer[256];
            const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
            if (n <= 0)
                closed = true;
            else
                got.append(buffer, static_cast<std::size_t>(n));
        }
        return got;
    }

private:
    int fd_;
};

TEST(Simd, anIdleOrStalledControlClientDoesNotBlockAnother)
{
    SimdProcess simd;
    const ControlConnection idle(simd.controlPort());
    const ControlConnection stalled(simd.controlPort());
    stalled.send("fault delay");  // half a line
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(simd.control("status"), "ok delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
    EXPECT_EQ(simd.control("fault delay-ms=5"), "ok delay-ms=5 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
    // The stalled one finishes its line and is answered on its own connection.
    stalled.send("-ms=0\n");
    bool closed = false;
    EXPECT_EQ(stalled.readUntilClosed(500ms, closed),
              "ok delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0\n");
    EXPECT_FALSE(closed);
}

TEST(Simd, theControlPortCutsOffStalledLinesAndClientsPastTheCap)
{
    SimdProcess simd({"--request-timeout-ms", "300", "--max-clients", "2"});
    const ControlConnection stalled(simd.controlPort());
    const ControlConnection idle(simd.controlPort());
    stalled.send("stat");
    bool closed = false;
    EXPECT_EQ(stalled.readUntilClosed(3s, closed), "error: line not finished within 300 ms\n");
    EXPECT_TRUE(closed);
    const ControlConnection second(simd.controlPort());  // in the place the stalled one left
    const ControlConnection third(simd.controlPort());
    EXPECT_EQ(third.readUntilClosed(3s, closed), "error: too many control clients (at most 2)\n");
    EXPECT_TRUE(closed);
    second.send("status\n");
    EXPECT_CONTAINS(second.readUntilClosed(300ms, closed), "ok delay-ms=0");
}

TEST(Simd, aMapWithoutJogCommandsStepsFromTheTargetRegisters)
{
    SimdProcess simd;
    RegisterMap map = loadRegisterMap("turntable-sim");
    map.commands.erase("jog_rotation");
    map.commands.erase("jog_tilt");
    auto table = makeModbusTurntable(simd.link(1), map);
    table->moveTo({0.2, 0.1});
    table->jog(TurntableAxis::Rotation, 0.3);
    table->jog(TurntableAxis::Tilt, -0.2);
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.5, 0.001);
    EXPECT_NEAR(table->status().position.tilt_deg, -0.1, 0.001);
    try {
        table->jog(TurntableAxis::Tilt, 35.0);
        FAIL() << "a jog past the soft limits was sent";
    } catch (const DeviceFault &e) {
        EXPECT_CONTAINS(std::string(e.what()), "is outside the soft limits (rotation -30..30 deg, tilt -30..30 deg)");
    }
}

} // namespace
} // namespace starbench::hal::modbus
