// The telemetry star sensor on real links: a pseudo-terminal (the sensor's end opened
// as a serial port by name), UDP and TCP; its commands; and the faults a run has to
// survive: a sensor that stops sending, a cable pulled (the pty closed), a garbage stream.
#include "../support/free_port.h"
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "hal/telemetry/telemetry_star_sensor.h"
#include "telemetry_fixture.h"

#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sched.h>
#include <sstream>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <random>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::telemetry {
namespace {

using namespace std::chrono_literals;
using ::starbench::testing_support::freeUdpPort;
using testing_support::simdContent;
using testing_support::simdDescription;
using Bytes = std::vector<std::uint8_t>;

// A sensor on the far end of a link: sends frame after frame at its own pace (as a
// sensor does) until stopped, through `send`.
class Emitter {
public:
    Emitter(std::function<void(const Bytes &)> send, std::chrono::milliseconds period,
            std::function<Bytes(int)> frame = nullptr)
        : send_(std::move(send)), period_(period), frame_(std::move(frame))
    {
        if (!frame_) {  // tagged by the sensor's own clock, which runs with the bench's
            const FrameDescription d = simdDescription();
            const double period_s = std::chrono::duration<double>(period).count();
            // A sensor tags each result on its own schedule; a loaded machine may send a
            // frame late, which is latency, not a different tag.
            frame_ = [d, period_s](int k) { return encodeFrame(d, simdContent(k, 3, k * period_s)); };
        }
        thread_ = std::thread([this] {
            const auto start = std::chrono::steady_clock::now();
            for (int k = 0; !stop_; ++k) {
                send_(frame_(k));
                sent_ = k + 1;
                // The sensor's output rate, not synchronisation: frame k + 1 is due a period
                // after frame k was due, however late frame k went out.
                std::this_thread::sleep_until(start + (k + 1) * period_);
            }
        });
    }
    ~Emitter() { stop(); }
    void stop()
    {
        stop_ = true;
        if (thread_.joinable())
            thread_.join();
    }
    int sent() const { return sent_; }

private:
    std::function<void(const Bytes &)> send_;
    std::chrono::milliseconds period_;
    std::function<Bytes(int)> frame_;
    std::atomic<bool> stop_{false};
    std::atomic<int> sent_{0};
    std::thread thread_;
};

void writeAll(int fd, const Bytes &b)
{
    std::size_t done = 0;
    while (done < b.size()) {
        const ssize_t n = ::write(fd, b.data() + done, b.size() - done);
        if (n <= 0)
            return;
        done += static_cast<std::size_t>(n);
    }
}

TelemetrySensorConfig serialConfig(const std::string &device, std::chrono::milliseconds timeout = 2000ms)
{
    TelemetrySensorConfig c;
    c.description = simdDescription();
    c.transport.kind = TransportConfig::Kind::Serial;
    c.transport.device = device;
    c.transport.baud = 921600;
    c.clock = modbus::makeRealTimeClock();
    c.timeout = timeout;
    return c;
}

void expectAStream(TelemetryStarSensor &sensor, double period_s)
{
    // The link learns the clock offset from its fastest frames: a few first.
    for (int warm_up = 0; warm_up < 8; ++warm_up)
        sensor.nextAttitude();
    const AttitudeSample a = sensor.nextAttitude();
    const AttitudeSample b = sensor.nextAttitude();
    const AttitudeSample c = sensor.nextAttitude();
    EXPECT_TRUE(a.valid);
    EXPECT_EQ(a.star_count, 3);
    EXPECT_NEAR(a.q_w * a.q_w + a.q_x * a.q_x + a.q_y * a.q_y + a.q_z * a.q_z, 1.0, 1e-9);
    // Time tags one period apart, carried onto the bench clock: in order, a whole number of
    // periods apart (a wait that came late takes a later frame; arrival times would not be
    // whole periods apart), never ahead of the clock.
    for (const double gap_s : {b.timestamp_s - a.timestamp_s, c.timestamp_s - b.timestamp_s}) {
        EXPECT_GE(gap_s, 0.75 * period_s);
        EXPECT_NEAR(gap_s / period_s, std::nearbyint(gap_s / period_s), 0.25) << gap_s;
    }
    const LinkStats s = sensor.linkStats();
    EXPECT_LE(c.timestamp_s, sensor.linkStats().last_frame_s + 1e-9);
    EXPECT_LT(s.tag_latency_p99_s, 0.05);
    EXPECT_GE(s.decoder.frames_good, 3u);
    EXPECT_EQ(s.decoder.frames_bad, 0u);
    EXPECT_TRUE(s.time_tagged);
    EXPECT_GE(s.tag_latency_p99_s, 0.0);
    EXPECT_LT(s.decode_latency_p99_s, 0.01);
    ASSERT_EQ(sensor.lastStars().size(), 3u);
    // The star block of the next sample, as the runner's star steps take it.
    EXPECT_TRUE(sensor.info().reports_centroids);
    const ReportedStars r = sensor.nextReportedStars();
    ASSERT_EQ(r.stars.size(), 3u);
    EXPECT_GT(r.timestamp_s, c.timestamp_s);
    EXPECT_GE(r.sequence, 12u);  // the link's twelfth sample at least
    EXPECT_NEAR(r.stars[1].x_px - r.stars[0].x_px, 10.0, 1e-4);  // as sent: 100.25 + 10 s + k
    EXPECT_NEAR(r.stars[2].y_px, 2000.5 - 14.0, 1e-4);
    EXPECT_NEAR(r.stars[0].x_px - 100.25, std::nearbyint(r.stars[0].x_px - 100.25), 1e-4);
    EXPECT_FALSE(r.truth.has_value());
    ASSERT_EQ(sensor.lastStars().size(), 3u);
    EXPECT_DOUBLE_EQ(sensor.lastStars()[0].x_px, r.stars[0].x_px);
}

TEST(TelemetrySensor, readsTheAttitudeStreamOverAPseudoTerminal)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device));
    Emitter emitter([&](const Bytes &b) { writeAll(pty.master_fd, b); }, 10ms);
    expectAStream(*sensor, 0.01);
    EXPECT_EQ(sensor->info().width_px, 2048);
    EXPECT_THROW(sensor->captureFull(), DeviceFault);
    EXPECT_THROW(sensor->captureWindow({0, 0, 16, 16}), DeviceFault);
    EXPECT_NEAR(sensor->temperatureC(), 21.5, 0.01);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 5.0);  // as the frames report it
    emitter.stop();
    modbus::closePseudoTerminal(pty);
}

// The scheduling policy and real-time priority of each thread of this process, from
// /proc/self/task/*/stat (fields 41 and 40, counted from 1, after the command in parentheses).
std::vector<std::pair<int, int>> threadPolicies()
{
    std::vector<std::pair<int, int>> out;
    for (const auto &task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream in(task.path() / "stat");
        std::string line;
        std::getline(in, line);
        const auto close = line.rfind(')');
        if (close == std::string::npos)
            continue;
        std::istringstream fields(line.substr(close + 2));
        std::vector<std::string> f{std::istream_iterator<std::string>(fields), {}};
        if (f.size() > 38)  // f[0] is field 3
            out.emplace_back(std::stoi(f[38]), std::stoi(f[37]));
    }
    return out;
}

TEST(TelemetrySensor, readerRunsAtTheRequestedRealTimePriority)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    TelemetrySensorConfig c = serialConfig(pty.device);
    c.realtime_priority = 100;
    try {
        auto refused = openTelemetrySensor(c);
        ADD_FAILURE() << "priority 100 was taken";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("realtime_priority must be 0 (the normal scheduler) or 1 .. 99, got 100"),
                  std::string::npos) << e.what();
    }
    const auto fifoThreads = [] {
        const auto p = threadPolicies();
        return std::count(p.begin(), p.end(), std::pair<int, int>{SCHED_FIFO, 37});
    };
    ASSERT_EQ(fifoThreads(), 0);
    c.realtime_priority = 37;
    std::unique_ptr<TelemetryStarSensor> sensor;
    try {
        sensor = openTelemetrySensor(c);
    } catch (const DeviceFault &e) {  // a workstation without CAP_SYS_NICE: refused, named
        EXPECT_NE(std::string(e.what()).find("realtime_priority 37: the reader thread could not be given SCHED_FIFO"),
                  std::string::npos) << e.what();
        EXPECT_EQ(fifoThreads(), 0);
        modbus::closePseudoTerminal(pty);
        return;
    }
    EXPECT_EQ(fifoThreads(), 1);  // the reader, and no other thread of this process
    EXPECT_EQ(sensor->linkStats().realtime_priority, 37);
    Emitter emitter([&](const Bytes &b) { writeAll(pty.master_fd, b); }, 10ms);
    expectAStream(*sensor, 0.01);
    EXPECT_NE(describeLinkStats(sensor->linkStats()).find("(reader SCHED_FIFO 37)"), std::string::npos);
    emitter.stop();
    sensor.reset();
    EXPECT_EQ(fifoThreads(), 0);
    modbus::closePseudoTerminal(pty);
}

TEST(TelemetrySensor, readsTheAttitudeStreamOverUdpAndAnswersTheSender)
{
    TelemetrySensorConfig c = serialConfig("");
    c.transport.kind = TransportConfig::Kind::Udp;
    c.transport.bind_address = "127.0.0.1";
    c.transport.port = freeUdpPort();
    auto sensor = openTelemetrySensor(c);
    const int out = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(c.transport.port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    Emitter emitter([&](const Bytes &b) { ::sendto(out, b.data(), b.size(), 0, reinterpret_cast<sockaddr *>(&to), sizeof to); },
                    10ms);
    expectAStream(*sensor, 0.01);
    // A command goes back to the sensor that sent the frames.
    sensor->setExposure(100.0);
    pollfd p{out, POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 2000), 1);
    std::uint8_t reply[64];
    const ssize_t n = ::recv(out, reply, sizeof reply, 0);
    const Bytes want = encodeCommand(c.description, "exposure", 100.0);
    ASSERT_EQ(n, static_cast<ssize_t>(want.size()));
    EXPECT_EQ(Bytes(reply, reply + n), want);
    EXPECT_EQ((Bytes{reply[0], reply[1], reply[2], reply[3], reply[4]}), (Bytes{0xEB, 0x91, 0x01, 0x03, 0xE8}));  // 1000 x 0.1 ms
    emitter.stop();
    ::close(out);
}

TEST(TelemetrySensor, readsTheAttitudeStreamOverTcp)
{
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr *>(&a), sizeof a), 0);
    ASSERT_EQ(::listen(listener, 1), 0);
    socklen_t len = sizeof a;
    ::getsockname(listener, reinterpret_cast<sockaddr *>(&a), &len);
    TelemetrySensorConfig c = serialConfig("");
    c.transport.kind = TransportConfig::Kind::Tcp;
    c.transport.address = "127.0.0.1";
    c.transport.port = ntohs(a.sin_port);
    auto sensor = openTelemetrySensor(c);
    const int peer = ::accept(listener, nullptr, nullptr);
    ASSERT_GE(peer, 0);
    {
        Emitter emitter([&](const Bytes &b) { writeAll(peer, b); }, 10ms);
        expectAStream(*sensor, 0.01);
    }
    // The sensor closes its end: the next wait ends at once with the link named.
    ::close(peer);
    const auto start = std::chrono::steady_clock::now();
    try {
        sensor->nextAttitude();
        ADD_FAILURE() << "a sample from a closed connection";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find("closed by the other end"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
    ::close(listener);
}

TEST(TelemetrySensor, commandsFollowTheDescriptionAndOutOfRangeIsRefusedUnsent)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device));
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 0.0);  // not known before a frame reports it
    EXPECT_THROW(sensor->setExposure(5000.0), DeviceFault);
    EXPECT_THROW(sensor->setExposure(0.0), DeviceFault);
    EXPECT_THROW(sensor->setGain(2.0), DeviceFault);  // no gain command in this format
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 0.0);
    sensor->setMode("track");
    sensor->reset();
    sensor->setAttitudeRate(4.0);
    EXPECT_DOUBLE_EQ(sensor->attitudeRateHz(), 4.0);
    EXPECT_THROW(sensor->setMode("warp"), DeviceFault);
    const FrameDescription d = simdDescription();
    sensor->setExposure(20.0);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 20.0);
    Bytes want = encodeCommand(d, "mode", std::nullopt, "track");
    const Bytes reset = encodeCommand(d, "reset", std::nullopt);
    const Bytes rate = encodeCommand(d, "rate", 4.0);
    want.insert(want.end(), reset.begin(), reset.end());
    want.insert(want.end(), rate.begin(), rate.end());
    const Bytes exposure = encodeCommand(d, "exposure", 20.0);
    want.insert(want.end(), exposure.begin(), exposure.end());
    Bytes got;
    while (got.size() < want.size()) {
        pollfd p{pty.master_fd, POLLIN, 0};
        ASSERT_EQ(::poll(&p, 1, 2000), 1) << "only " << got.size() << " bytes";
        std::uint8_t buffer[256];
        const ssize_t n = ::read(pty.master_fd, buffer, sizeof buffer);
        ASSERT_GT(n, 0);
        got.insert(got.end(), buffer, buffer + n);
    }
    EXPECT_EQ(got, want);  // nothing from the refused ones
    EXPECT_EQ((Bytes{want[0], want[1], want[2], want[3]}), (Bytes{0xEB, 0x91, 0x02, 0x02}));
    modbus::closePseudoTerminal(pty);
}

TEST(TelemetrySensor, aSensorThatStopsSendingIsAFaultWithinTheTimeout)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device, 300ms));
    {
        Emitter emitter([&](const Bytes &b) { writeAll(pty.master_fd, b); }, 10ms);
        const AttitudeSample kept = sensor->nextAttitude();
        EXPECT_TRUE(kept.valid);
    }
    const auto start = std::chrono::steady_clock::now();
    try {
        sensor->nextAttitude();
        ADD_FAILURE() << "a sample from a silent sensor";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find("no good frame for 300 ms"), std::string::npos) << e.what();
    }
    const auto waited = std::chrono::steady_clock::now() - start;
    EXPECT_GE(waited, 290ms);
    EXPECT_LT(waited, 1500ms);
    modbus::closePseudoTerminal(pty);
}

TEST(TelemetrySensor, aPulledCableEndsTheWaitAtOnce)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device, 5000ms));
    {
        Emitter emitter([&](const Bytes &b) { writeAll(pty.master_fd, b); }, 10ms);
        EXPECT_TRUE(sensor->nextAttitude().valid);
    }
    modbus::closePseudoTerminal(pty);  // both ends of the pair gone: a hang-up on the sensor's line
    const auto start = std::chrono::steady_clock::now();
    try {
        sensor->nextAttitude();
        ADD_FAILURE() << "a sample from a closed line";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find("serial /dev/pts/"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);  // well inside the 5 s timeout
    EXPECT_FALSE(sensor->linkStats().fault.empty());
    EXPECT_THROW(sensor->setMode("track"), DeviceFault);
}

TEST(TelemetrySensor, aGarbageStreamIsAFaultAndCountsItsBadFrames)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device, 400ms));
    std::mt19937 random(11);
    Emitter emitter([&](const Bytes &b) { writeAll(pty.master_fd, b); }, 5ms, [&](int k) {
        Bytes b(200);
        for (auto &x : b)
            x = static_cast<std::uint8_t>(random());
        b[static_cast<std::size_t>(k % 100)] = 0xEB;  // false syncs now and then
        b[static_cast<std::size_t>(k % 100) + 1] = 0x90;
        return b;
    });
    int sent_at_fault = 0;
    try {
        sensor->nextAttitude();
        ADD_FAILURE() << "a sample from garbage";
    } catch (const DeviceFault &e) {
        sent_at_fault = emitter.sent();
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find("0 good"), std::string::npos) << e.what();
    }
    emitter.stop();
    const LinkStats s = sensor->linkStats();
    EXPECT_EQ(s.decoder.frames_good, 0u);
    EXPECT_GT(s.decoder.frames_bad, 10u);
    // Every byte sent during the wait was read and counted (a loaded machine sends fewer
    // than the nominal 80 blocks in 400 ms; the last one or two may still be in flight).
    EXPECT_GE(sent_at_fault, 20);
    EXPECT_GE(s.bytes_received, 200u * static_cast<std::size_t>(sent_at_fault - 2));
    EXPECT_LE(s.bytes_received, 200u * static_cast<std::size_t>(emitter.sent()));
    modbus::closePseudoTerminal(pty);
}

// The link status the device panel and the bench check read: known good, bad and missing
// frames (tagged 0.2 s apart at the description's 5 Hz) are counted as such.
TEST(TelemetrySensor, theLinkStatusCountsGoodBadAndDroppedFrames)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    auto sensor = openTelemetrySensor(serialConfig(pty.device));
    StarSensor &plain = *sensor;
    const SensorLinkStatus before = plain.linkStatus();
    EXPECT_TRUE(before.has_link);
    EXPECT_TRUE(before.connected);
    EXPECT_EQ(before.frames_good, 0u);
    EXPECT_FALSE(plain.info().sends_pixels);

    const FrameDescription d = simdDescription();
    Bytes stream;
    auto add = [&](const Bytes &b) { stream.insert(stream.end(), b.begin(), b.end()); };
    for (int k : {0, 1, 2})
        add(encodeFrame(d, simdContent(k)));
    for (int k : {2, 3}) {  // two frames whose check fails
        Bytes bad = encodeFrame(d, simdContent(k));
        bad[bad.size() / 2] ^= 0x5A;
        add(bad);
    }
    for (int k : {3, 4, 7, 8, 9})  // 5 and 6 never sent
        add(encodeFrame(d, simdContent(k)));
    writeAll(pty.master_fd, stream);

    SensorLinkStatus s;
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    do {
        s = plain.linkStatus();
        std::this_thread::yield();
    } while (s.frames_good < 8 && std::chrono::steady_clock::now() < deadline);
    EXPECT_TRUE(s.connected);
    EXPECT_EQ(s.frames_good, 8u);
    EXPECT_EQ(s.frames_bad, 2u);
    EXPECT_EQ(s.bad_check, 2u);
    EXPECT_EQ(s.frames_dropped, 2u);
    EXPECT_NEAR(s.badShare(), 0.2, 1e-12);
    EXPECT_NEAR(s.droppedShare(), 0.2, 1e-12);
    EXPECT_NE(s.link.find(pty.device), std::string::npos) << s.link;
    EXPECT_GE(s.latency_ms, 0.0);
    EXPECT_EQ(sensor->linkStats().frames_dropped, 2u);

    modbus::closePseudoTerminal(pty);  // the cable pulled: no longer connected
    const auto lost = std::chrono::steady_clock::now() + 5s;
    do {
        s = plain.linkStatus();
        std::this_thread::yield();
    } while (s.connected && std::chrono::steady_clock::now() < lost);
    EXPECT_FALSE(s.connected);
    EXPECT_FALSE(s.fault.empty());
}

TEST(TelemetrySensor, aSensorWithoutALinkAnswersNoLink)
{
    class Plain final : public StarSensor {
    public:
        SensorInfo info() const override { return {}; }
        void setExposure(double) override {}
        double exposureMs() const override { return 1.0; }
        void setGain(double) override {}
        double gainEPerAdu() const override { return 1.0; }
        Frame captureFull() override { return {}; }
        Frame captureWindow(const PixelWindow &) override { return {}; }
        double temperatureC() const override { return 20.0; }
        void setAttitudeRate(double) override {}
        double attitudeRateHz() const override { return 5.0; }
        AttitudeSample nextAttitude() override { return {}; }
    } plain;
    EXPECT_FALSE(plain.linkStatus().has_link);
    EXPECT_TRUE(plain.info().sends_pixels);
    EXPECT_EQ(plain.linkStatus().badShare(), 0.0);
}

TEST(TelemetrySensor, aMissingSerialPortIsRefusedNamingIt)
{
    try {
        openTelemetrySensor(serialConfig("/dev/nonexistent-telemetry"));
        ADD_FAILURE() << "opened a port that is not there";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find("/dev/nonexistent-telemetry"), std::string::npos);
    }
}

} // namespace
} // namespace starbench::hal::telemetry
