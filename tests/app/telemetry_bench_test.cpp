// A bench file that puts the star sensor on its telemetry ("backend": "telemetry"): read,
// refused naming the field when wrong, and opened into a bench whose sensor reads the
// frames arriving on a pseudo-terminal.
#include "app/bench_config.h"
#include "app/composition_root.h"
#include "hal/api/device_fault.h"
#include "hal/modbus/pseudo_terminal.h"
#include "hal/telemetry/frame_encoder.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <thread>
#include <unistd.h>

namespace starbench::app {
namespace {

using namespace std::chrono_literals;

QByteArray benchWith(const std::string &star_sensor)
{
    return QByteArray::fromStdString(R"({"schema": "starbench.bench", "version": 1, "devices": {
        "turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"}, "environment": {"backend": "sim"},
        "star_sensor": )" + star_sensor + "}}");
}

std::string refusal(const std::string &star_sensor)
{
    try {
        parseBenchConfig(benchWith(star_sensor), "bench.json");
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(TelemetryBench, aTelemetrySensorEntryIsRead)
{
    const BenchConfig c = parseBenchConfig(
        benchWith(R"({"backend": "telemetry", "description": "simd-attitude", "timeout_ms": 750,
                      "transport": {"kind": "serial", "device": "/dev/ttyUSB0", "baud": 460800, "parity": "E", "stop_bits": 2}})"),
        "bench.json");
    const auto *t = std::get_if<TelemetryBackend>(&c.star_sensor);
    ASSERT_TRUE(t);
    EXPECT_EQ(backendName(c.star_sensor), "telemetry");
    EXPECT_EQ(t->description, "simd-attitude");
    EXPECT_EQ(t->timeout_ms, 750);
    EXPECT_EQ(t->realtime_priority, 0);  // the normal scheduler unless asked
    EXPECT_EQ(t->transport.device, "/dev/ttyUSB0");
    EXPECT_EQ(t->transport.baud, 460800);
    EXPECT_EQ(t->transport.parity, 'E');
    EXPECT_EQ(t->transport.stop_bits, 2);
    const BenchConfig udp = parseBenchConfig(
        benchWith(R"({"backend": "telemetry", "description": "x.json",
                      "transport": {"kind": "udp", "port": 1504, "bind": "127.0.0.1", "peer": "10.0.0.7:1600"}})"),
        "bench.json");
    const auto &u = std::get<TelemetryBackend>(udp.star_sensor).transport;
    EXPECT_EQ(u.kind, hal::telemetry::TransportConfig::Kind::Udp);
    EXPECT_EQ(u.peer_address, "10.0.0.7");
    EXPECT_EQ(u.peer_port, 1600);
    const BenchConfig fifo = parseBenchConfig(
        benchWith(R"({"backend": "telemetry", "description": "simd-attitude", "realtime_priority": 50,
                      "transport": {"kind": "serial", "device": "/dev/ttyUSB0"}})"),
        "bench.json");
    EXPECT_EQ(std::get<TelemetryBackend>(fifo.star_sensor).realtime_priority, 50);
}

TEST(TelemetryBench, aWrongEntryIsRefusedNamingTheField)
{
    EXPECT_EQ(refusal(R"({"backend": "telemetry", "description": "simd-attitude",
                          "transport": {"kind": "serial", "device": "/dev/ttyS0", "baud": 12345}})"),
              "bench.json: devices.star_sensor.transport.baud: expected a standard rate (1200 .. 4000000, e.g. 9600, "
              "115200, 921600), got 12345");
    EXPECT_EQ(refusal(R"({"backend": "telemetry", "description": "simd-attitude",
                          "transport": {"kind": "can", "device": "can0"}})"),
              "bench.json: devices.star_sensor.transport.kind: expected \"serial\", \"udp\" or \"tcp\", got \"can\"");
    EXPECT_EQ(refusal(R"({"backend": "telemetry", "description": "simd-attitude",
                          "transport": {"kind": "udp", "port": 1504, "peer": "nohost"}})"),
              "bench.json: devices.star_sensor.transport.peer: expected \"host:port\", got \"nohost\"");
    EXPECT_EQ(refusal(R"({"backend": "telemetry", "description": "simd-attitude", "realtime_priority": 0,
                          "transport": {"kind": "serial", "device": "/dev/ttyS0"}})"),
              "bench.json: devices.star_sensor.realtime_priority: expected a whole number in 1 .. 99, got 0");
    EXPECT_NE(refusal(R"({"backend": "telemetry", "transport": {"kind": "tcp", "address": "a", "port": 1}})")
                  .find("devices.star_sensor.description"),
              std::string::npos);
    const std::string table = [] {
        try {
            parseBenchConfig(QByteArray(R"({"schema": "starbench.bench", "version": 1, "devices": {
                "turntable": {"backend": "telemetry", "description": "simd-attitude", "transport": {"kind": "udp", "port": 9}},
                "star_simulator": {"backend": "sim"}, "environment": {"backend": "sim"}, "star_sensor": {"backend": "sim"}}})"),
                             "bench.json");
        } catch (const std::invalid_argument &e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    }();
    EXPECT_NE(table.find("\"telemetry\" serves only the star sensor"), std::string::npos) << table;
}

TEST(TelemetryBench, theBenchReadsTheSensorsFramesFromItsSerialPort)
{
    hal::modbus::PseudoTerminal pty = hal::modbus::openPseudoTerminal();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.json"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(benchWith(R"({"backend": "telemetry", "description": "simd-attitude",
                             "transport": {"kind": "serial", "device": ")" + pty.device + R"(", "baud": 115200}})"));
    file.close();
    BenchChoice choice;
    choice.configuration = path.toStdString();
    hal::Bench bench = makeBench(choice);
    ASSERT_TRUE(bench.star_sensor);
    EXPECT_NE(bench.description.find("star_sensor telemetry simd-attitude on serial " + pty.device), std::string::npos)
        << bench.description;
    EXPECT_FALSE(bench.deterministic);
    const hal::telemetry::FrameDescription d = hal::telemetry::loadNamedDescription("simd-attitude");
    std::atomic<bool> stop{false};
    std::thread sensor([&] {  // the sensor on the far end, at its own 100 Hz
        for (int k = 0; !stop; ++k) {
            hal::telemetry::FrameContent c;
            c.values = {{"mode", 2}, {"ticks", 10000.0 * k}, {"stars_used", 7}};
            const auto bytes = hal::telemetry::encodeFrame(d, c);
            if (::write(pty.master_fd, bytes.data(), bytes.size()) < 0)
                break;
            std::this_thread::sleep_for(10ms);
        }
    });
    const hal::AttitudeSample a = bench.star_sensor->nextAttitude();
    const hal::AttitudeSample b = bench.star_sensor->nextAttitude();
    stop = true;
    sensor.join();
    EXPECT_TRUE(a.valid);
    EXPECT_EQ(a.star_count, 7);
    EXPECT_GT(b.timestamp_s, a.timestamp_s);
    EXPECT_LE(b.timestamp_s, bench.clock->nowS());
    hal::modbus::closePseudoTerminal(pty);
}

TEST(TelemetryBench, anUnknownDescriptionIsRefusedNamingTheBenchField)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.json"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(benchWith(R"({"backend": "telemetry", "description": "nosuch",
                             "transport": {"kind": "udp", "port": 1, "bind": "127.0.0.1"}})"));
    file.close();
    BenchChoice choice;
    choice.configuration = path.toStdString();
    try {
        makeBench(choice);
        ADD_FAILURE() << "opened an unknown description";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("devices.star_sensor.description: unknown telemetry description \"nosuch\" "
                                             "(shipped: simd-attitude"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace starbench::app
