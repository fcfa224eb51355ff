#include "app/simd/simd.h"

#include "app/simd/control_channel.h"
#include "app/simd/sim_units.h"
#include "app/simd/simd_options.h"
#include "app/simd/telemetry_emitter.h"
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/modbus_server.h"
#include "hal/remote/sensor_server.h"
#include "hal/sim/sim_devices.h"
#include "hal/sim/sim_profile.h"
#include "hal/telemetry/frame_description.h"

#include <QFile>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace starbench::simd {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

extern "C" void onStopSignal(int) { g_stop_requested = 1; }

void installSignalHandlers()
{
    struct sigaction stop{};
    stop.sa_handler = onStopSignal;
    sigemptyset(&stop.sa_mask);
    sigaction(SIGINT, &stop, nullptr);
    sigaction(SIGTERM, &stop, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
}

hal::sim::SimConfig loadConfig(const SimdOptions &o)
{
    const QString name = QString::fromStdString(o.profile);
    const bool is_path = name.contains(QLatin1Char('/')) || name.endsWith(QLatin1String(".json"));
    hal::sim::SimConfig config;
    if (is_path) {
        config = hal::sim::readProfileFile(o.profile).config;  // bounded, regular files only
    } else {
        QFile file(QStringLiteral(":/profiles/%1.json").arg(name));
        if (!file.open(QIODevice::ReadOnly))
            throw std::invalid_argument("unknown profile \"" + o.profile + "\" (shipped: default, ideal; or a JSON file)");
        config = hal::sim::parseProfile(file.readAll(), o.profile).config;
    }
    for (const std::string &assignment : o.overrides)
        hal::sim::applyOverride(config, assignment);
    config.clock = hal::sim::ClockMode::RealTime;
    return config;
}

// What the control port can change, and how.
class Controller {
public:
    Controller(hal::modbus::ModbusServer &server, hal::remote::SensorServer &sensor_server, SimdWorld &world,
               TurntableUnit &turntable, std::vector<SimUnit *> units, SimdFaults faults)
        : server_(server), sensor_server_(sensor_server), world_(world), turntable_(turntable),
          units_(std::move(units)), faults_(faults)
    {
        apply();
    }

    std::string handle(const std::string &line)
    {
        const auto space = line.find(' ');
        const std::string command = line.substr(0, space);
        const std::string argument = space == std::string::npos ? "" : line.substr(space + 1);
        std::lock_guard lock(server_.unitMutex());
        try {
            if (command == "fault") {
                SimdFaults next = faults_;
                applyFaultSpec(next, argument);
                faults_ = next;
                apply();
                return "ok " + faults_.describe();
            }
            if (command == "sim") {
                if (argument.rfind("faults.", 0) != 0)
                    return "error: sim takes a fault-mode key (faults.NAME=VALUE), got \"" + argument + "\"";
                hal::sim::SimConfig c = world_.config();
                c.faults = world_.world().faults();
                hal::sim::applyOverride(c, argument);
                world_.world().setFaults(c.faults);
                return "ok";
            }
            if (command == "reset") {
                world_.reset();
                for (SimUnit *u : units_)
                    u->reset();
                faults_ = SimdFaults{};
                apply();
                return "ok";
            }
            if (command == "status")
                return "ok " + faults_.describe();
            if (command == "requests")
                return "ok sensor-requests-in-progress=" + std::to_string(sensor_server_.requestsInProgress());
        } catch (const std::invalid_argument &e) {
            return std::string("error: ") + e.what();
        }
        return "error: unknown command \"" + command + "\" (expected fault SPEC, sim faults.KEY=VALUE, reset, status or requests)";
    }

private:
    void apply()
    {
        server_.setFaults(faults_.server);
        sensor_server_.setFaults(faults_.sensor);
        turntable_.setFrozen(faults_.freeze_turntable);
    }

    hal::modbus::ModbusServer &server_;
    hal::remote::SensorServer &sensor_server_;
    SimdWorld &world_;
    TurntableUnit &turntable_;
    std::vector<SimUnit *> units_;
    SimdFaults faults_;
};

// --idle-timeout-s, --request-timeout-ms and --max-clients, for each service.
hal::modbus::ServerLimits modbusLimitsOf(const SimdOptions &o)
{
    return {std::chrono::seconds(o.idle_timeout_s), std::chrono::milliseconds(o.request_timeout_ms), o.max_clients};
}
hal::remote::SensorServerLimits sensorLimitsOf(const SimdOptions &o)
{
    return {std::chrono::seconds(o.idle_timeout_s), std::chrono::milliseconds(o.request_timeout_ms), o.max_clients};
}
ControlLimits controlLimitsOf(const SimdOptions &o)
{
    return {std::chrono::seconds(o.idle_timeout_s), std::chrono::milliseconds(o.request_timeout_ms), o.max_clients};
}

// The star-sensor server on --sensor-port, or next to the Modbus port; when that one is
// taken and no port was asked for, on a free one.
std::unique_ptr<hal::remote::SensorServer> openSensorServer(const SimdOptions &options,
                                                            const hal::remote::SensorServer::SensorSource &source)
{
    try {
        return std::make_unique<hal::remote::SensorServer>(options.address, sensorPortOf(options), source,
                                                           sensorLimitsOf(options));
    } catch (const hal::remote::SensorServerBindError &) {
        if (options.sensor_port >= 0 || sensorPortOf(options) == 0)
            throw;
    }
    return std::make_unique<hal::remote::SensorServer>(options.address, 0, source, sensorLimitsOf(options));
}

// Symbolic links DIR/NAME to the serial lines, removed again when simd stops.
class SerialLineLinks {
public:
    explicit SerialLineLinks(std::string dir) : dir_(std::move(dir)) {}
    ~SerialLineLinks()
    {
        for (const std::filesystem::path &link : links_) {
            std::error_code ignored;
            std::filesystem::remove(link, ignored);
        }
    }
    SerialLineLinks(const SerialLineLinks &) = delete;
    SerialLineLinks &operator=(const SerialLineLinks &) = delete;

    // Throws std::invalid_argument naming the link that cannot be made.
    std::string add(const std::string &name, const std::string &device)
    {
        const std::filesystem::path link = std::filesystem::path(dir_) / name;
        std::error_code error;
        if (std::filesystem::is_symlink(link, error))
            std::filesystem::remove(link, error);  // left by a simd that was killed
        std::filesystem::create_symlink(device, link, error);
        if (error)
            throw std::invalid_argument("--rtu-links: cannot link " + link.string() + " to " + device + ": "
                                        + error.message());
        links_.push_back(link);
        return link.string();
    }

private:
    std::string dir_;
    std::vector<std::filesystem::path> links_;
};

} // namespace

int runSimd(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
    SimdOptions options;
    try {
        options = parseSimdOptions(args);
    } catch (const std::invalid_argument &e) {
        err << "starbench-simd: " << e.what() << "\n" << simdUsage();
        return 2;
    }
    if (options.help) {
        out << simdUsage();
        return 0;
    }
    try {
        SimdWorld world(loadConfig(options));
        TurntableUnit turntable(hal::modbus::loadRegisterMap("turntable-sim"), world);
        StarSimulatorUnit star_simulator(hal::modbus::loadRegisterMap("star-simulator-sim"), world);
        // The chamber map: the lab sensor's registers at the same addresses, so a client
        // with either map reads the same unit.
        EnvironmentUnit environment(hal::modbus::loadRegisterMap("chamber-sim"), world);

        hal::modbus::ModbusServer server(options.address, options.port, modbusLimitsOf(options));
        server.addUnit(options.turntable_unit, turntable);
        server.addUnit(options.star_simulator_unit, star_simulator);
        server.addUnit(options.environment_unit, environment);
        // The star sensor of the same world: the remote sensor sees the remote table. Each
        // request takes the world current at that moment (a reset replaces it).
        const hal::remote::SensorServer::SensorSource source = [&world, &server] {
            std::shared_ptr<hal::sim::SimWorld> current;
            {
                std::lock_guard lock(server.unitMutex());
                current = world.shared();
            }
            return hal::remote::SensorServer::Served{std::make_shared<hal::sim::SimStarSensor>(current),
                                                     std::make_shared<hal::sim::SimClockDevice>(current)};
        };
        const std::unique_ptr<hal::remote::SensorServer> sensor_server = openSensorServer(options, source);
        std::ostringstream serial_lines;
        SerialLineLinks links(options.rtu_links_dir);
        if (options.serve_rtu) {
            const std::pair<const char *, int> instruments[] = {{"turntable", options.turntable_unit},
                                                                {"star-simulator", options.star_simulator_unit},
                                                                {"environment", options.environment_unit}};
            for (const auto &[name, unit] : instruments) {
                const std::string device = server.addSerialLine(unit);
                serial_lines << "starbench-simd: serving modbus-rtu " << name << " unit " << unit << " on "
                             << (options.rtu_links_dir.empty() ? device : links.add(name, device) + " -> " + device)
                             << "\n";
            }
        }
        // The same sensor as telemetry frames, when asked for.
        std::unique_ptr<TelemetryEmitter> telemetry;
        if (options.telemetry_pty || !options.telemetry_udp.empty()) {
            telemetry = std::make_unique<TelemetryEmitter>(
                hal::telemetry::loadNamedDescription(options.telemetry_format), [&world, &server] {
                    std::lock_guard lock(server.unitMutex());
                    return world.shared();
                },
                options.telemetry_pty, options.telemetry_udp);
            if (telemetry->ptyDevice().size())
                serial_lines << "starbench-simd: serving telemetry " << options.telemetry_format << " on "
                             << (options.rtu_links_dir.empty() ? telemetry->ptyDevice()
                                                               : links.add("star-sensor", telemetry->ptyDevice()) + " -> " +
                                                                     telemetry->ptyDevice())
                             << "\n";
            if (!options.telemetry_udp.empty())
                serial_lines << "starbench-simd: serving telemetry " << options.telemetry_format << " to udp "
                             << options.telemetry_udp << "\n";
        }
        Controller controller(server, *sensor_server, world, turntable, {&turntable, &star_simulator, &environment},
                              options.faults);
        ControlChannel control(options.address, options.control_port,
                               [&](const std::string &line) { return controller.handle(line); },
                               controlLimitsOf(options));

        installSignalHandlers();
        out << "starbench-simd: units: turntable " << options.turntable_unit << ", star simulator "
            << options.star_simulator_unit << ", environment monitor " << options.environment_unit << "\n"
            << "starbench-simd: faults: " << options.faults.describe() << "\n"
            << "starbench-simd: control on " << options.address << ":" << control.port() << "\n"
            << "starbench-simd: serving star-sensor on " << sensor_server->address() << ":" << sensor_server->port()
            << "\n"
            << serial_lines.str() << "starbench-simd: serving modbus-tcp on " << server.address() << ":" << server.port() << std::endl;
        server.run([] { return g_stop_requested != 0; });
        out << "starbench-simd: stopped" << std::endl;
        return 0;
    } catch (const std::invalid_argument &e) {
        err << "starbench-simd: " << e.what() << std::endl;
        return 2;
    } catch (const hal::modbus::ServerBindError &e) {
        err << "starbench-simd: " << e.what() << std::endl;
        return 2;
    } catch (const hal::remote::SensorServerBindError &e) {
        err << "starbench-simd: " << e.what() << std::endl;
        return 2;
    } catch (const std::exception &e) {
        err << "starbench-simd: " << e.what() << std::endl;
        return 1;
    }
}

} // namespace starbench::simd
