#pragma once

#include "hal/modbus/modbus_server.h"

#include <string>
#include <string_view>
#include <vector>

namespace starbench::simd {

// The failures starbench-simd injects: the server's (delay, exception, dropped
// connections, corrupt replies) and the simulated turntable's freeze.
struct SimdFaults {
    hal::modbus::ServerFaults server;
    bool freeze_turntable = false;
    std::string describe() const;  // "delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0"
};

// Applies one fault specification: delay-ms=N, exception=CODE, drop-after=N,
// freeze-turntable[=0|1], corrupt[=0|1], or none (clears them all). Throws
// std::invalid_argument naming the specification.
void applyFaultSpec(SimdFaults &faults, std::string_view spec);

struct SimdOptions {
    std::string address = "127.0.0.1";
    int port = 1502;          // 0: a free port
    int control_port = 0;     // the line-protocol control port; 0: a free port
    std::string profile = "default";  // a shipped simulator profile or a JSON file
    std::vector<std::string> overrides;  // "dotted.key=value"
    SimdFaults faults;
    int turntable_unit = 1;
    int star_simulator_unit = 2;
    int environment_unit = 3;
    bool help = false;
};

// Parses the command line (argv[0] excluded). Throws std::invalid_argument naming the
// option that is wrong.
SimdOptions parseSimdOptions(const std::vector<std::string> &args);
std::string simdUsage();

} // namespace starbench::simd
