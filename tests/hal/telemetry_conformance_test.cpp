// The attitude-stream conformance suite against the telemetry star sensor, reading the
// simd-attitude frames a starbench-simd sends over a pseudo-terminal and over UDP, with
// the star simulator of the same world over Modbus TCP. Real time. (The frame suite does
// not apply: telemetry carries no pixels, like the attitude suite does not apply to
// recorded frames.)
#include "../support/free_port.h"
#include "hal/conformance/star_sensor_conformance.h"
#include "hal/modbus/modbus_backends.h"
#include "hal/telemetry/telemetry_star_sensor.h"
#include "modbus_simd_process.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <regex>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace starbench::hal::conformance {
namespace {

using testing_support::freeUdpPort;
using testing_support::SimdProcess;

struct TelemetrySimd {
    int udp_port = freeUdpPort();
    SimdProcess process{{"--telemetry-pty", "--telemetry-udp", "127.0.0.1:" + std::to_string(udp_port)}};
    std::string pty_device = [this] {
        std::smatch m;
        if (!std::regex_search(process.output(), m, std::regex("serving telemetry simd-attitude on (/dev/pts/[0-9]+)")))
            throw std::runtime_error("no telemetry pty in: " + process.output());
        return m[1].str();
    }();
};

TelemetrySimd &sharedSimd()
{
    static TelemetrySimd simd;
    return simd;
}

BenchFactory telemetryFactory(bool over_udp)
{
    return {over_udp ? "TelemetryUdp" : "TelemetryPty", [over_udp] {
                TelemetrySimd &simd = sharedSimd();
                if (simd.process.control("reset") != "ok")
                    throw std::runtime_error("starbench-simd did not reset");
                Bench bench;
                bench.description = "telemetry star sensor on starbench-simd";
                bench.clock = modbus::makeRealTimeClock();
                telemetry::TelemetrySensorConfig c;
                c.description = telemetry::loadNamedDescription("simd-attitude");
                if (over_udp) {
                    c.transport.kind = telemetry::TransportConfig::Kind::Udp;
                    c.transport.bind_address = "127.0.0.1";
                    c.transport.port = simd.udp_port;
                } else {
                    c.transport.device = simd.pty_device;
                    c.transport.baud = 921600;
                }
                c.clock = bench.clock;
                c.timeout = std::chrono::milliseconds(3000);
                bench.star_sensor = telemetry::openTelemetrySensor(std::move(c));
                bench.star_simulator = modbus::makeModbusStarSimulator(simd.process.link(2),
                                                                       modbus::loadRegisterMap("star-simulator-sim"));
                // A frame of the world before the reset may still be on its way: the bench
                // is fresh once frames of the new world have come.
                bench.star_sensor->nextAttitude();
                bench.star_sensor->nextAttitude();
                bench.star_sensor->nextAttitude();
                return bench;
            }};
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StarSensorConformance);
INSTANTIATE_TEST_SUITE_P(Telemetry, StarSensorAttitudeConformance,
                         testing::Values(telemetryFactory(false), telemetryFactory(true)), factoryName);

} // namespace
} // namespace starbench::hal::conformance
