#pragma once

#include "hal/api/bench.h"

#include <cstdint>
#include <string>

namespace starbench::app {

enum class BenchClock { Virtual, RealTime };

struct BenchChoice {
    std::string kind = "sim";   // only "sim" is built in
    std::uint64_t seed = 1;
    BenchClock clock = BenchClock::Virtual;
};

// The one place that turns a choice of bench into devices. Throws std::invalid_argument
// naming an unknown bench kind.
hal::Bench makeBench(const BenchChoice &choice);

} // namespace starbench::app
