#pragma once

#include "hal/api/bench.h"
#include "hal/sim/sim_config.h"

#include <memory>

namespace starbench::hal::sim {

class SimWorld;

// A bench whose four devices share one SimWorld built from `config`.
Bench makeSimulatedBench(const SimConfig &config);

// The same, also handing out the world, for tests and tools that switch fault modes at
// run time or read the truth.
Bench makeSimulatedBench(const SimConfig &config, std::shared_ptr<SimWorld> &world);

} // namespace starbench::hal::sim
