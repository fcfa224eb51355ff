#include "app/composition_root.h"

#include "app/bench_config.h"
#include "app/profiles.h"
#include "hal/sim/sim_bench.h"

#include <QDir>
#include <stdexcept>

namespace starbench::app {
namespace {

hal::sim::ClockMode clockModeOf(BenchClock clock)
{
    return clock == BenchClock::Virtual ? hal::sim::ClockMode::Virtual : hal::sim::ClockMode::RealTime;
}

std::string simDescription(const hal::sim::SimProfile &profile, const hal::sim::SimConfig &config)
{
    return "simulated bench, profile " + profile.name + " (seed " + std::to_string(config.seed) + ", "
           + (config.clock == hal::sim::ClockMode::Virtual ? "virtual" : "real-time") + " clock)";
}

// The simulated bench of kind "sim": a profile, overrides and seed.
hal::Bench makeSimBench(const BenchChoice &choice)
{
    QStringList overrides;
    for (const std::string &o : choice.overrides)
        overrides << QString::fromStdString(o);
    const hal::sim::SimProfile profile = loadProfile(QString::fromStdString(choice.profile), overrides);
    hal::sim::SimConfig config = profile.config;
    if (choice.seed)
        config.seed = *choice.seed;
    config.clock = clockModeOf(choice.clock);
    hal::Bench bench = hal::sim::makeSimulatedBench(config);
    bench.description = simDescription(profile, config);
    return bench;
}

// A profile path in a bench file is relative to the file's folder.
QString profileOf(const BenchConfig &config)
{
    const QString profile = QString::fromStdString(config.sim.profile);
    const bool is_path = profile.contains(QLatin1Char('/')) || profile.endsWith(QLatin1String(".json"));
    if (!is_path || config.directory.empty() || QDir::isAbsolutePath(profile))
        return profile;
    return QDir(QString::fromStdString(config.directory)).filePath(profile);
}

// An override message without applyOverride's "--set" prefix, for the file's sim.set.
std::string withoutSetPrefix(const std::string &message)
{
    const auto colon = message.find(": ");
    if (message.rfind("--set", 0) == 0 && colon != std::string::npos)
        return message.substr(colon + 2);
    return message;
}

hal::Bench makeConfiguredBench(const BenchConfig &config, const BenchChoice &choice)
{
    for (BenchDevice device : kBenchDevices) {
        const DeviceBackend &backend = config.device(device);
        if (!std::holds_alternative<SimBackend>(backend))
            throw std::invalid_argument(config.source + ": devices." + std::string(benchDeviceKey(device))
                                        + ": backend \"" + std::string(backendName(backend))
                                        + "\" is not available in this build (available: sim)");
    }
    // Every device is on "sim": they share one world.
    hal::sim::SimProfile profile =
        loadProfile(choice.profile_explicit ? QString::fromStdString(choice.profile) : profileOf(config));
    for (std::size_t i = 0; i < config.sim.overrides.size(); ++i) {
        try {
            hal::sim::applyOverride(profile.config, config.sim.overrides[i]);
        } catch (const std::invalid_argument &e) {
            throw std::invalid_argument(config.source + ": sim.set[" + std::to_string(i)
                                        + "]: " + withoutSetPrefix(e.what()));
        }
    }
    for (const std::string &assignment : choice.overrides)
        hal::sim::applyOverride(profile.config, assignment);
    hal::sim::SimConfig sim = profile.config;
    if (choice.seed)
        sim.seed = *choice.seed;
    else if (config.sim.seed)
        sim.seed = *config.sim.seed;
    sim.clock = clockModeOf(choice.clock);
    hal::Bench bench = hal::sim::makeSimulatedBench(sim);
    bench.description = simDescription(profile, sim) + ", configured by " + config.source;
    return bench;
}

} // namespace

hal::Bench makeBench(const BenchChoice &choice)
{
    if (!choice.configuration.empty())
        return makeConfiguredBench(loadBenchConfig(QString::fromStdString(choice.configuration)), choice);
    if (choice.kind == "sim")
        return makeSimBench(choice);
    // Any other kind names a bench configuration: a file, or one that StarBench ships.
    const QString kind = QString::fromStdString(choice.kind);
    if (kind.contains(QLatin1Char('/')) || kind.endsWith(QLatin1String(".json")) || shippedBenchNames().contains(kind))
        return makeConfiguredBench(loadBenchConfig(kind), choice);
    throw std::invalid_argument("unknown bench \"" + choice.kind + "\" (available: sim, or a bench configuration: "
                                + "shipped " + shippedBenchNames().join(QStringLiteral(", ")).toStdString()
                                + " or the path of a JSON file)");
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
