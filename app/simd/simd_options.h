#pragma once

#include "hal/modbus/modbus_server.h"
#include "hal/remote/sensor_server.h"

#include <string>
#include <string_view>
#include <vector>

namespace starbench::simd {

// The failures starbench-simd injects: the Modbus server's (delay, exception, dropped
// connections, corrupt replies), the simulated turntable's freeze and the star-sensor
// link's (delay, dropped connections).
struct SimdFaults {
    hal::modbus::ServerFaults server;
    bool freeze_turntable = false;
    hal::remote::SensorLinkFaults sensor;
    // "delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0", and
    // " sensor-delay-ms=N sensor-drop-after=N" when a sensor-link fault is set.
    std::string describe() const;
};

// Applies one fault specification: delay-ms=N, exception=CODE, drop-after=N,
// freeze-turntable[=0|1], corrupt[=0|1], sensor-delay-ms=N, sensor-drop-after=N, or
// none (clears them all). Throws std::invalid_argument naming the specification.
void applyFaultSpec(SimdFaults &faults, std::string_view spec);

struct SimdOptions {
    std::string address = "127.0.0.1";
    int port = 1502;          // 0: a free port
    int control_port = 0;     // the line-protocol control port; 0: a free port
    int sensor_port = -1;     // the star-sensor port; 0: a free port; -1: next to `port` (a free one when `port` is 0)
    std::string profile = "default";  // a shipped simulator profile or a JSON file
    std::vector<std::string> overrides;  // "dotted.key=value"
    SimdFaults faults;
    int turntable_unit = 1;
    int star_simulator_unit = 2;
    int environment_unit = 3;
    // Each service's connections (Modbus TCP, star sensor, control): closed after this
    // long without a request (0: never), a request begun must be whole within
    // request_timeout_ms, at most max_clients at once.
    int idle_timeout_s = 60;
    int request_timeout_ms = 5000;
    int max_clients = 16;
    bool serve_rtu = false;      // each instrument also on its own pseudo-terminal serial line
    std::string rtu_links_dir;   // when set: symbolic links to the lines, named by instrument
    // The simulated sensor's attitude and centroids as telemetry frames (docs/TELEMETRY.md):
    // on a pseudo-terminal (its device printed; linked as DIR/star-sensor with --rtu-links)
    // and/or as UDP datagrams to telemetry_udp ("host:port"), in telemetry_format.
    bool telemetry_pty = false;
    std::string telemetry_udp;
    std::string telemetry_format = "simd-attitude";  // a shipped description or a JSON file
    bool help = false;
};

// Parses the command line (argv[0] excluded). Throws std::invalid_argument naming the
// option that is wrong.
SimdOptions parseSimdOptions(const std::vector<std::string> &args);
// The star-sensor port to listen on: --sensor-port, else the Modbus port + 1 (0 when
// that is 0 or past 65535).
int sensorPortOf(const SimdOptions &options);
std::string simdUsage();

} // namespace starbench::simd
