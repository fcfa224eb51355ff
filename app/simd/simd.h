#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace starbench::simd {

// starbench-simd: serves a simulated bench's instruments over Modbus TCP, and its star
// sensor over the star-sensor protocol (docs/SENSOR_PROTOCOL.md), until SIGINT or
// SIGTERM. `args` excludes the program name. Returns the exit code: 0 stopped, 2 bad
// options, profile or address (the port in use), 1 any other failure.
int runSimd(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

} // namespace starbench::simd
