#pragma once

#include "hal/api/bench.h"

#include <cstdint>
#include <optional>
#include <QTextStream>
#include <string>
#include <vector>

namespace starbench::app {

enum class BenchClock { Virtual, RealTime };

struct BenchChoice {
    // "sim": the simulated bench from `profile`, `overrides` and `seed`. Any other kind
    // names a bench configuration (shipped name or file), as `configuration` does.
    std::string kind = "sim";
    std::string profile = "default";    // simulator profile: a shipped name or a JSON file
    std::vector<std::string> overrides; // "dotted.key=value", applied after the profile
    std::optional<std::uint64_t> seed;  // replaces the profile's seed when given
    BenchClock clock = BenchClock::Virtual;
    // A bench configuration (app/bench_config.h): a shipped name (resources/benches) or
    // the path of a JSON file; empty for none. When given it says which backend each device uses and
    // `kind` is not consulted; its "sim" section sets up the simulated devices, and the
    // fields above still win over it: `profile` replaces its sim.profile when
    // `profile_explicit`, `overrides` apply after its sim.set, `seed` replaces its seed.
    // The same holds for a configuration named by `kind`.
    std::string configuration;
    bool profile_explicit = false; // `profile` was chosen (on the command line)
};

// The one place that turns a choice of bench into devices. A configuration with any
// device on modbus-tcp/modbus-rtu opens it through hal/modbus and runs the whole bench on
// the real-time clock (not deterministic), whatever `clock` says. Throws
// std::invalid_argument naming an unknown bench kind, the configuration, profile file,
// key or register map that is wrong, or the device whose backend this build does not
// have; std::runtime_error naming the device that cannot be reached.
hal::Bench makeBench(const BenchChoice &choice);

// makeBench on the given clock for a command: on failure prints "starbench: <why>" to
// `err` and returns nothing (the caller exits with code 2).
std::optional<hal::Bench> openBench(BenchChoice choice, BenchClock clock, QTextStream &err);

} // namespace starbench::app
