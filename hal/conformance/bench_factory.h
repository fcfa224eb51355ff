#pragma once

#include "hal/api/bench.h"

#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <string>

namespace starbench::hal::conformance {

// How a conformance suite gets a fresh bench of one backend family. Each suite needs only
// its own device on the bench (and the clock where it says so); the others may be null.
struct BenchFactory {
    std::string name;                   // shown in the test names
    std::function<Bench()> make;
    // The star sensor accepts any exposure and gain in its range. A source that cannot
    // change them (recorded frames, a camera that refuses the controls) sets this false:
    // the suite then expects every change to be refused with a DeviceFault instead.
    bool sensor_settings_adjustable = true;
};

inline std::ostream &operator<<(std::ostream &os, const BenchFactory &f) { return os << f.name; }
inline std::string factoryName(const testing::TestParamInfo<BenchFactory> &info) { return info.param.name; }

} // namespace starbench::hal::conformance
