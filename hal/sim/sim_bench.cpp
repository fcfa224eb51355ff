#include "hal/sim/sim_bench.h"

#include "hal/sim/sim_devices.h"

#include <memory>
#include <string>

namespace starbench::hal::sim {

Bench makeSimulatedBench(const SimConfig &config)
{
    std::shared_ptr<SimWorld> world;
    return makeSimulatedBench(config, world);
}

Bench makeSimulatedBench(const SimConfig &config, std::shared_ptr<SimWorld> &world)
{
    world = std::make_shared<SimWorld>(config);
    Bench bench;
    bench.description = "simulated bench (seed " + std::to_string(config.seed) + ", "
                        + (config.clock == ClockMode::Virtual ? "virtual clock" : "real-time clock") + ")";
    bench.turntable = std::make_unique<SimTurntable>(world);
    bench.star_simulator = std::make_unique<SimStarSimulator>(world);
    bench.star_sensor = std::make_unique<SimStarSensor>(world);
    bench.environment = std::make_unique<SimEnvironmentMonitor>(world);
    bench.clock = std::make_shared<SimClockDevice>(world);
    bench.deterministic = config.clock == ClockMode::Virtual;
    return bench;
}

} // namespace starbench::hal::sim
