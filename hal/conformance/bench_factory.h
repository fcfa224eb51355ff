#pragma once

#include "hal/api/bench.h"

#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <string>

namespace starbench::hal::conformance {

// How a conformance suite gets a fresh bench of one backend family.
struct BenchFactory {
    std::string name;                   // shown in the test names
    std::function<Bench()> make;
};

inline std::ostream &operator<<(std::ostream &os, const BenchFactory &f) { return os << f.name; }
inline std::string factoryName(const testing::TestParamInfo<BenchFactory> &info) { return info.param.name; }

} // namespace starbench::hal::conformance
