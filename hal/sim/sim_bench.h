#pragma once

#include "hal/api/bench.h"
#include "hal/sim/sim_config.h"

namespace starbench::hal::sim {

// A bench whose four devices share one SimWorld built from `config`.
Bench makeSimulatedBench(const SimConfig &config);

} // namespace starbench::hal::sim
