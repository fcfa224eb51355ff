#include "app/composition_root.h"

#include "app/profiles.h"
#include "hal/sim/sim_bench.h"

#include <stdexcept>

namespace starbench::app {

hal::Bench makeBench(const BenchChoice &choice)
{
    if (choice.kind == "sim") {
        QStringList overrides;
        for (const std::string &o : choice.overrides)
            overrides << QString::fromStdString(o);
        const hal::sim::SimProfile profile = loadProfile(QString::fromStdString(choice.profile), overrides);
        hal::sim::SimConfig config = profile.config;
        if (choice.seed)
            config.seed = *choice.seed;
        config.clock = choice.clock == BenchClock::Virtual ? hal::sim::ClockMode::Virtual
                                                           : hal::sim::ClockMode::RealTime;
        hal::Bench bench = hal::sim::makeSimulatedBench(config);
        bench.description = "simulated bench, profile " + profile.name + " (seed " + std::to_string(config.seed) + ", "
                            + (config.clock == hal::sim::ClockMode::Virtual ? "virtual" : "real-time") + " clock)";
        return bench;
    }
    throw std::invalid_argument("unknown bench \"" + choice.kind + "\" (available: sim)");
}

std::optional<hal::Bench> openBench(BenchChoice choice, BenchClock clock, QTextStream &err)
{
    choice.clock = clock;
    try {
        return makeBench(choice);
    } catch (const std::exception &e) {
        err << "starbench: " << e.what() << "\n";
        return std::nullopt;
    }
}

} // namespace starbench::app
