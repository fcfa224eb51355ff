#include "app/composition_root.h"

#include "app/bench_config.h"
#include "app/profiles.h"
#include "core/json/json_error.h"
#include "hal/camera/camera_star_sensor.h"
#include "hal/camera/genicam_star_sensor.h"
#include "hal/modbus/modbus_backends.h"
#include "hal/remote/remote_star_sensor.h"
#include "hal/replay/replay_star_sensor.h"
#include "hal/telemetry/telemetry_star_sensor.h"
#include "hal/sim/sim_bench.h"

#include <QDir>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace starbench::app {
namespace {

hal::sim::ClockMode clockModeOf(BenchClock clock)
{
    return clock == BenchClock::Virtual ? hal::sim::ClockMode::Virtual : hal::sim::ClockMode::RealTime;
}

std::string simDescription(const hal::sim::SimProfile &profile, const hal::sim::SimConfig &config)
{
    return "simulated bench, profile " + profile.name + " (seed " + std::to_string(config.seed) + ", " +
           (config.clock == hal::sim::ClockMode::Virtual ? "virtual" : "real-time") + " clock)";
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

// A path a bench file gives, resolved: relative to the file's folder unless absolute, or
// unchanged for a bench with no file; an empty one stays empty.
QString pathInBenchFile(const BenchConfig &config, const QString &path)
{
    if (path.isEmpty() || config.directory.empty() || QDir::isAbsolutePath(path))
        return path;
    return QDir(QString::fromStdString(config.directory)).filePath(path);
}

// A field that names a shipped file (a profile, a register map) or gives a path: a path has
// a '/' or ends in ".json", and is resolved as pathInBenchFile does.
QString shippedNameOrPath(const BenchConfig &config, const std::string &field)
{
    const QString text = QString::fromStdString(field);
    const bool is_path = text.contains(QLatin1Char('/')) || text.endsWith(QLatin1String(".json"));
    return is_path ? pathInBenchFile(config, text) : text;
}

QString profileOf(const BenchConfig &config)
{
    return shippedNameOrPath(config, config.sim.profile);
}

// The simulated world of the devices on "sim", from the file's sim section and the choice.
struct ConfiguredSim {
    hal::sim::SimProfile profile;
    hal::sim::SimConfig config;
};

ConfiguredSim configuredSim(const BenchConfig &config, const BenchChoice &choice)
{
    hal::sim::SimProfile profile =
        loadProfile(choice.profile_explicit ? QString::fromStdString(choice.profile) : profileOf(config));
    for (std::size_t i = 0; i < config.sim.overrides.size(); ++i) {
        try {
            hal::sim::applyOverride(profile.config, config.sim.overrides[i]);
        } catch (const hal::sim::OverrideError &e) {
            throw json::JsonFieldError(config.source, json::indexPath("sim.set", i),
                                       e.path() + " to be " + e.expected(), e.got());
        }
    }
    for (const std::string &assignment : choice.overrides)
        hal::sim::applyOverride(profile.config, assignment);
    hal::sim::SimConfig sim = profile.config;
    if (choice.seed)
        sim.seed = *choice.seed;
    else if (config.sim.seed)
        sim.seed = *config.sim.seed;
    return {std::move(profile), sim};
}

const QJsonObject *modbusEntryOf(const DeviceBackend &backend)
{
    if (const auto *tcp = std::get_if<ModbusTcpBackend>(&backend))
        return &tcp->entry;
    if (const auto *rtu = std::get_if<ModbusRtuBackend>(&backend))
        return &rtu->entry;
    return nullptr;
}

// One Modbus device of a bench file: its link and its register map (a map path is
// relative to the file's folder). Every error names the file and the device's field.
class ModbusDeviceOpener {
public:
    ModbusDeviceOpener(const BenchConfig &config, BenchDevice device, const QJsonObject &entry)
        : field_(config.source + ": devices." + std::string(benchDeviceKey(device)))
    {
        const hal::modbus::DeviceEntry parsed =
            hal::modbus::parseDeviceEntry(entry, config.source, "devices." + std::string(benchDeviceKey(device)));
        link_ = parsed.link;
        if (parsed.limits)
            bench_limits_ = hal::modbus::ModbusTurntable::BenchLimits{
                *parsed.limits, config.source, "devices." + std::string(benchDeviceKey(device)) + ".limits"};
        const QString map = shippedNameOrPath(config, parsed.register_map);
        try {
            map_ = hal::modbus::loadRegisterMap(map.toStdString());
        } catch (const std::exception &e) {
            throw std::invalid_argument(field_ + ".register_map: " + e.what());
        }
    }

    // The soft limits the file gives the turntable (readDevice refuses them elsewhere).
    const std::optional<hal::modbus::ModbusTurntable::BenchLimits> &benchLimits() const { return bench_limits_; }

    // Opens the device with `make(link, map)`; a device that cannot be reached throws
    // std::runtime_error naming the device.
    template <typename Make> auto open(Make make) const
    {
        try {
            return make(link_, map_);
        } catch (const std::invalid_argument &e) {
            const std::string what = e.what();
            if (what.rfind(field_, 0) == 0)  // names its field of the file already
                throw;
            throw std::invalid_argument(field_ + ": " + what);
        } catch (const std::exception &e) {
            throw std::runtime_error(field_ + ": " + e.what());
        }
    }

private:
    std::string field_;
    hal::modbus::LinkConfig link_;
    hal::modbus::RegisterMap map_;
    std::optional<hal::modbus::ModbusTurntable::BenchLimits> bench_limits_;
};

// Replaces the bench's device with the Modbus one the file names, if it names one.
void openModbusDevices(const BenchConfig &config, hal::Bench &bench)
{
    using hal::modbus::LinkConfig;
    using hal::modbus::RegisterMap;
    if (const QJsonObject *entry = modbusEntryOf(config.turntable)) {
        const ModbusDeviceOpener opener(config, BenchDevice::Turntable, *entry);
        bench.turntable = opener.open([&opener](const LinkConfig &l, const RegisterMap &m) {
            return hal::modbus::makeModbusTurntable(l, m, opener.benchLimits());
        });
    }
    if (const QJsonObject *entry = modbusEntryOf(config.star_simulator))
        bench.star_simulator = ModbusDeviceOpener(config, BenchDevice::StarSimulator, *entry)
                                   .open([](const LinkConfig &l, const RegisterMap &m) {
                                       return hal::modbus::makeModbusStarSimulator(l, m);
                                   });
    if (const QJsonObject *entry = modbusEntryOf(config.environment))
        bench.environment = ModbusDeviceOpener(config, BenchDevice::Environment, *entry)
                                .open([&bench](const LinkConfig &l, const RegisterMap &m) {
                                    return hal::modbus::makeModbusEnvironmentMonitor(l, m, bench.clock);
                                });
}

// A locally simulated sensor images the local world's table, not a remote one.
bool sensorMissesTheTable(const BenchConfig &config)
{
    return std::holds_alternative<SimBackend>(config.star_sensor) && !std::holds_alternative<SimBackend>(config.turntable);
}

std::string mixedDescription(const BenchConfig &config, const std::string &sim_part)
{
    std::string text = "bench configured by " + config.source + ":";
    for (BenchDevice device : kBenchDevices) {
        text += std::string(device == BenchDevice::Turntable ? " " : ", ") +
                std::string(benchDeviceKey(device)) + " ";
        const DeviceBackend &backend = config.device(device);
        if (const auto *tcp = std::get_if<ModbusTcpBackend>(&backend))
            text += "modbus-tcp " + tcp->address + ":" + std::to_string(tcp->port) + " unit " +
                    std::to_string(tcp->unit_id);
        else if (const auto *rtu = std::get_if<ModbusRtuBackend>(&backend))
            text += "modbus-rtu " + rtu->device + " unit " + std::to_string(rtu->unit_id);
        else if (const auto *frames = std::get_if<ReplayBackend>(&backend))
            text += "replay " + frames->path;
        else if (const auto *camera = std::get_if<CameraBackend>(&backend))
            text += camera->camera.describe();
        else if (const auto *remote = std::get_if<SimdBackend>(&backend))
            text += "simd " + remote->address + ":" + std::to_string(remote->port);
        else if (const auto *telemetry = std::get_if<TelemetryBackend>(&backend))
            text += "telemetry " + telemetry->description + " on " + telemetry->transport.describe();
        else if (const auto *genicam = std::get_if<GenicamBackend>(&backend))
            text += genicam->camera.describe();
        else
            text += "sim";
    }
    text += "; real-time clock";
    if (!sim_part.empty())
        text += "; " + sim_part;
    if (sensorMissesTheTable(config))
        text += "; star sensor simulated locally; it does not see the remote table";
    return text;
}

hal::Bench makeConfiguredBench(const BenchConfig &config, const BenchChoice &choice)
{
    bool any_modbus = false;
    const auto *replay = std::get_if<ReplayBackend>(&config.star_sensor);
    const auto *remote_sensor = std::get_if<SimdBackend>(&config.star_sensor);
    const auto *camera = std::get_if<CameraBackend>(&config.star_sensor);
    const auto *telemetry = std::get_if<TelemetryBackend>(&config.star_sensor);
    const auto *genicam = std::get_if<GenicamBackend>(&config.star_sensor);
    for (BenchDevice device : kBenchDevices) {
        const DeviceBackend &backend = config.device(device);
        if (modbusEntryOf(backend)) {
            any_modbus = true;
        } else if (!std::holds_alternative<SimBackend>(backend) &&
                   !(device == BenchDevice::StarSensor && (replay || remote_sensor || camera || telemetry || genicam))) {
            throw std::invalid_argument(
                config.source + ": devices." + std::string(benchDeviceKey(device)) + ": backend \"" +
                std::string(backendName(backend)) +
                "\" is not available in this build (available: sim, modbus-tcp, modbus-rtu; replay, simd, camera, "
                "telemetry and genicam for the star sensor)");
        }
    }
    if (!any_modbus && !replay && !remote_sensor && !camera && !telemetry && !genicam) {
        // Every device is on "sim": they share one world.
        auto [profile, sim] = configuredSim(config, choice);
        sim.clock = clockModeOf(choice.clock);
        hal::Bench bench = hal::sim::makeSimulatedBench(sim);
        bench.description = simDescription(profile, sim) + ", configured by " + config.source;
        bench.stated_star_magnitude_range = config.star_magnitude_range;
        return bench;
    }
    // Modbus devices and a simd star sensor are real instruments: the whole bench runs on the wall clock, and
    // the devices left on "sim" come from a world on the real-time clock.
    hal::Bench bench;
    std::string sim_part;
    if (config.anyOnSim()) {
        auto [profile, sim] = configuredSim(config, choice);
        sim.clock = hal::sim::ClockMode::RealTime;
        bench = hal::sim::makeSimulatedBench(sim);
        sim_part = "sim devices: profile " + profile.name + ", seed " + std::to_string(sim.seed);
    } else {
        bench.clock = hal::modbus::makeRealTimeClock();
    }
    bench.deterministic = false;
    openModbusDevices(config, bench);
    if (replay) {
        // Recorded frames: their own timestamps, on the wall clock like the rest.
        const QString path = pathInBenchFile(config, QString::fromStdString(replay->path));
        try {
            bench.star_sensor = hal::openReplaySensor(path.toStdString());
        } catch (const std::exception &e) {
            throw std::invalid_argument(config.source + ": devices.star_sensor: " + e.what());
        }
    }
    if (remote_sensor) {
        // The simulated sensor of a starbench-simd, stamped over to this bench's clock.
        hal::remote::RemoteSensorConfig link;
        link.host = remote_sensor->address;
        link.port = remote_sensor->port;
        link.response_timeout = std::chrono::milliseconds(remote_sensor->timeout_ms);
        link.connect_timeout = std::chrono::milliseconds(remote_sensor->connect_timeout_ms);
        link.clock = bench.clock;
        try {
            bench.star_sensor = hal::remote::makeRemoteStarSensor(link);
        } catch (const std::exception &e) {
            throw std::runtime_error(config.source + ": devices.star_sensor: " + e.what());
        }
    }
    if (camera) {
        // A live camera runs on the wall clock like the rest; a relative file or
        // sequence path starts at the bench file's folder.
        hal::CameraConfig camera_config = camera->camera;
        const bool file_source =
            camera_config.api == hal::CameraApi::Images || camera_config.api == hal::CameraApi::Ffmpeg;
        if (file_source)
            camera_config.source =
                pathInBenchFile(config, QString::fromStdString(camera_config.source)).toStdString();
        try {
            bench.star_sensor = hal::openCameraSensor(camera_config, bench.clock);
        } catch (const std::invalid_argument &e) {
            throw std::invalid_argument(config.source + ": devices.star_sensor: " + e.what());
        } catch (const std::exception &e) {
            throw std::runtime_error(config.source + ": devices.star_sensor: " + e.what());
        }
    }
    if (telemetry) {
        // The sensor's own frames, their time tags carried onto this bench's clock.
        hal::telemetry::TelemetrySensorConfig link;
        try {
            link.description = hal::telemetry::loadNamedDescription(telemetry->description, config.directory);
        } catch (const std::exception &e) {
            throw std::invalid_argument(config.source + ": devices.star_sensor.description: " + e.what());
        }
        link.transport = telemetry->transport;
        link.timeout = std::chrono::milliseconds(telemetry->timeout_ms);
        link.realtime_priority = telemetry->realtime_priority;
        link.clock = bench.clock;
        try {
            std::unique_ptr<hal::telemetry::TelemetryStarSensor> sensor = hal::telemetry::openTelemetrySensor(std::move(link));
            const hal::telemetry::TelemetryStarSensor *heard = sensor.get();  // owned by the bench, as long as it
            bench.sensor_link_report = [heard] { return hal::telemetry::describeLinkStats(heard->linkStats()); };
            bench.star_sensor = std::move(sensor);
        } catch (const std::exception &e) {
            throw std::runtime_error(config.source + ": devices.star_sensor: " + e.what());
        }
    }
    if (genicam) {
        // A GenICam camera: its frames stamped by the device, carried onto this bench's clock.
        try {
            std::unique_ptr<hal::GenicamStarSensor> sensor = hal::openGenicamSensor(genicam->camera, bench.clock);
            const hal::GenicamStarSensor *streamed = sensor.get();  // owned by the bench, as long as it
            bench.sensor_link_report = [streamed] { return streamed->describeLink(); };
            bench.star_sensor = std::move(sensor);
        } catch (const std::invalid_argument &e) {
            throw std::invalid_argument(config.source + ": devices.star_sensor: " + e.what());
        } catch (const std::exception &e) {
            throw std::runtime_error(config.source + ": devices.star_sensor: " + e.what());
        }
    }
    bench.description = mixedDescription(config, sim_part);
    if (sensorMissesTheTable(config) && !config.device_test)
        bench.measurement_problem = config.source + ": the star sensor is simulated locally and does not see the remote "
                                                    "turntable, so a run would not measure anything; put the sensor on "
                                                    "simd, replay, a camera, genicam or telemetry, or declare the bench \"device_test\": true";
    bench.stated_star_magnitude_range = config.star_magnitude_range;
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
    if (kind.contains(QLatin1Char('/')) || kind.endsWith(QLatin1String(".json")) ||
        shippedBenchNames().contains(kind))
        return makeConfiguredBench(loadBenchConfig(kind), choice);
    throw std::invalid_argument(
        "unknown bench \"" + choice.kind + "\" (available: sim, or a bench configuration: " + "shipped " +
        shippedBenchNames().join(QStringLiteral(", ")).toStdString() + " or the path of a JSON file)");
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
