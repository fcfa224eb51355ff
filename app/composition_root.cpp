#include "app/composition_root.h"

#include "hal/sim/sim_bench.h"

#include <stdexcept>

namespace starbench::app {

hal::Bench makeBench(const BenchChoice &choice)
{
    if (choice.kind == "sim") {
        hal::sim::SimConfig config;
        config.seed = choice.seed;
        config.clock = choice.clock == BenchClock::Virtual ? hal::sim::ClockMode::Virtual
                                                           : hal::sim::ClockMode::RealTime;
        return hal::sim::makeSimulatedBench(config);
    }
    throw std::invalid_argument("unknown bench \"" + choice.kind + "\" (available: sim)");
}

} // namespace starbench::app
