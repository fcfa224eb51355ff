#pragma once

#include "hal/api/bench.h"

#include <cstdint>
#include <QTextStream>
#include <optional>
#include <string>
#include <vector>

namespace starbench::app {

enum class BenchClock { Virtual, RealTime };

struct BenchChoice {
    std::string kind = "sim";           // only "sim" is built in
    std::string profile = "default";    // simulator profile: a shipped name or a JSON file
    std::vector<std::string> overrides; // "dotted.key=value", applied after the profile
    std::optional<std::uint64_t> seed;  // replaces the profile's seed when given
    BenchClock clock = BenchClock::Virtual;
};

// The one place that turns a choice of bench into devices. Throws std::invalid_argument
// naming an unknown bench kind, or the profile file or key that is wrong.
hal::Bench makeBench(const BenchChoice &choice);

// makeBench on the given clock for a command: on failure prints "starbench: <why>" to
// `err` and returns nothing (the caller exits with code 2).
std::optional<hal::Bench> openBench(BenchChoice choice, BenchClock clock, QTextStream &err);

} // namespace starbench::app
