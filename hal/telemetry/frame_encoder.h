#pragma once

// Frames and commands built from a description: what a sensor following the description
// would send (the simulated sensor of starbench-simd, tests), and the commands StarBench
// sends to it. The escape rule of the framing is applied after the sync word.
#include "hal/telemetry/frame_description.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal::telemetry {

struct FrameContent {
    std::array<double, 4> q_wxyz = {1, 0, 0, 0};
    std::map<std::string, double> values;  // by field name (values, not raw: raw = (value - offset) / scale)
    std::vector<std::map<std::string, double>> stars;  // one map per star, by star field name
};

// Throws std::invalid_argument when a value does not fit its field or too many stars are given.
std::vector<std::uint8_t> encodeFrame(const FrameDescription &d, const FrameContent &content);

// The command `name` with its value (a number, or a name of the value's "names"). Throws
// DeviceFault when the description has no such command, the value is outside the range
// or a name is unknown.
std::vector<std::uint8_t> encodeCommand(const FrameDescription &d, const std::string &name, std::optional<double> value,
                                        const std::string &named = {});

// A command as a sensor receives it (the sensor's side: starbench-simd, tests).
struct ReceivedCommand {
    std::string name;
    double value = 0.0;  // the parameter's value (a named one: its number); 0 for reset
    std::string named;   // the parameter's name when it has names ("track")
};
// Matches a command of the description at the start of `data` (commands unescaped).
// Returns it with `consumed` its length; or nothing, with `consumed` 0 when `data` may be
// the start of a command still arriving, 1 when no command starts here (skip a byte).
std::optional<ReceivedCommand> matchCommand(const FrameDescription &d, const std::uint8_t *data, std::size_t size,
                                            std::size_t *consumed);

// The escape rule applied to the bytes after the sync word (the marker and the bytes of the
// sync word are escaped).
std::vector<std::uint8_t> escapeFrame(const Framing &f, const std::vector<std::uint8_t> &frame);

} // namespace starbench::hal::telemetry
