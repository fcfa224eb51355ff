#include "app/simd/simd_options.h"

#include <charconv>
#include <stdexcept>

namespace starbench::simd {
namespace {

int integerIn(std::string_view text, int lo, int hi, const std::string &what)
{
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
        throw std::invalid_argument(what + " must be an integer " + std::to_string(lo) + ".." + std::to_string(hi)
                                    + ", got \"" + std::string(text) + "\"");
    return value;
}

bool flagValue(std::string_view name, std::string_view value, bool has_value)
{
    if (!has_value || value == "1" || value == "on" || value == "true")
        return true;
    if (value == "0" || value == "off" || value == "false")
        return false;
    throw std::invalid_argument("fault " + std::string(name) + " takes 0 or 1, got \"" + std::string(value) + "\"");
}

} // namespace

std::string SimdFaults::describe() const
{
    std::string text = server.describe() + " freeze-turntable=" + (freeze_turntable ? "1" : "0");
    if (sensor.any())
        text.append(" ").append(sensor.describe());  // not " " + a temporary: GCC 12 -Wrestrict at -O3
    return text;
}

void applyFaultSpec(SimdFaults &faults, std::string_view spec)
{
    const auto eq = spec.find('=');
    const std::string_view name = spec.substr(0, eq);
    const bool has_value = eq != std::string_view::npos;
    const std::string_view value = has_value ? spec.substr(eq + 1) : std::string_view();
    auto needValue = [&] {
        if (!has_value)
            throw std::invalid_argument("fault " + std::string(name) + " needs a value (" + std::string(name) + "=N)");
    };
    if (name == "none" && !has_value) {
        faults = SimdFaults{};
    } else if (name == "delay-ms") {
        needValue();
        faults.server.delay_ms = integerIn(value, 0, 60000, "fault delay-ms");
    } else if (name == "exception") {
        needValue();
        faults.server.exception_code = integerIn(value, 0, 11, "fault exception (a Modbus exception code, 0: off)");
    } else if (name == "drop-after") {
        needValue();
        faults.server.drop_after = integerIn(value, 0, 1000000, "fault drop-after");
    } else if (name == "sensor-delay-ms") {
        needValue();
        faults.sensor.delay_ms = integerIn(value, 0, 60000, "fault sensor-delay-ms");
    } else if (name == "sensor-drop-after") {
        needValue();
        faults.sensor.drop_after = integerIn(value, 0, 1000000, "fault sensor-drop-after");
    } else if (name == "freeze-turntable") {
        faults.freeze_turntable = flagValue(name, value, has_value);
    } else if (name == "corrupt") {
        faults.server.corrupt = flagValue(name, value, has_value);
    } else {
        throw std::invalid_argument("unknown fault \"" + std::string(spec)
                                    + "\" (expected delay-ms=N, exception=CODE, drop-after=N, freeze-turntable, "
                                      "corrupt, sensor-delay-ms=N, sensor-drop-after=N or none)");
    }
}

SimdOptions parseSimdOptions(const std::vector<std::string> &args)
{
    SimdOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        auto value = [&]() -> const std::string & {
            if (i + 1 >= args.size())
                throw std::invalid_argument(arg + " needs a value");
            return args[++i];
        };
        if (arg == "--help" || arg == "-h")
            o.help = true;
        else if (arg == "--address")
            o.address = value();
        else if (arg == "--port")
            o.port = integerIn(value(), 0, 65535, "--port");
        else if (arg == "--sensor-port")
            o.sensor_port = integerIn(value(), 0, 65535, "--sensor-port");
        else if (arg == "--control-port")
            o.control_port = integerIn(value(), 0, 65535, "--control-port");
        else if (arg == "--profile")
            o.profile = value();
        else if (arg == "--set")
            o.overrides.push_back(value());
        else if (arg == "--fault")
            applyFaultSpec(o.faults, value());
        else if (arg == "--turntable-unit")
            o.turntable_unit = integerIn(value(), 0, 255, "--turntable-unit");
        else if (arg == "--star-simulator-unit")
            o.star_simulator_unit = integerIn(value(), 0, 255, "--star-simulator-unit");
        else if (arg == "--idle-timeout-s")
            o.idle_timeout_s = integerIn(value(), 0, 86400, "--idle-timeout-s");
        else if (arg == "--request-timeout-ms")
            o.request_timeout_ms = integerIn(value(), 1, 600000, "--request-timeout-ms");
        else if (arg == "--max-clients")
            o.max_clients = integerIn(value(), 1, 256, "--max-clients");
        else if (arg == "--rtu")
            o.serve_rtu = true;
        else if (arg == "--rtu-links") {
            o.rtu_links_dir = value();
            o.serve_rtu = true;
            if (o.rtu_links_dir.empty())
                throw std::invalid_argument("--rtu-links needs a directory");
        } else if (arg == "--telemetry-pty")
            o.telemetry_pty = true;
        else if (arg == "--telemetry-udp") {
            o.telemetry_udp = value();
            const auto colon = o.telemetry_udp.rfind(':');
            if (colon == std::string::npos || colon == 0)
                throw std::invalid_argument("--telemetry-udp takes HOST:PORT, got \"" + o.telemetry_udp + "\"");
            integerIn(std::string_view(o.telemetry_udp).substr(colon + 1), 1, 65535, "--telemetry-udp's port");
        } else if (arg == "--telemetry-format")
            o.telemetry_format = value();
        else if (arg == "--environment-unit")
            o.environment_unit = integerIn(value(), 0, 255, "--environment-unit");
        else
            throw std::invalid_argument("unknown option \"" + arg + "\" (see --help)");
    }
    if (o.turntable_unit == o.star_simulator_unit || o.turntable_unit == o.environment_unit
        || o.star_simulator_unit == o.environment_unit)
        throw std::invalid_argument("the three instruments need three different unit identifiers");
    return o;
}

int sensorPortOf(const SimdOptions &options)
{
    if (options.sensor_port >= 0)
        return options.sensor_port;
    return options.port == 0 || options.port >= 65535 ? 0 : options.port + 1;
}

std::string simdUsage()
{
    return "usage: starbench-simd [options]\n"
           "Serves the simulated turntable, star simulator and environment monitor over Modbus TCP\n"
           "(and RTU with --rtu; register maps: docs/MODBUS.md) and the simulated star sensor over the star-sensor\n"
           "protocol (docs/SENSOR_PROTOCOL.md), all from one world on the real-time clock.\n"
           "  --address A             IPv4 address to listen on (default 127.0.0.1)\n"
           "  --port P                Modbus TCP port (default 1502; 0 picks a free one)\n"
           "  --sensor-port P         star-sensor port (default: the Modbus port + 1; 0 picks a free one)\n"
           "  --control-port P        line-protocol control port (default 0: a free one)\n"
           "  --profile NAME|FILE     simulator profile (default \"default\")\n"
           "  --set KEY=VALUE         override a profile key (repeatable)\n"
           "  --fault SPEC            delay-ms=N | exception=CODE | drop-after=N | freeze-turntable | corrupt\n"
           "                          | sensor-delay-ms=N | sensor-drop-after=N | none (repeatable)\n"
           "  --turntable-unit N      unit identifier of the turntable (default 1)\n"
           "  --star-simulator-unit N unit identifier of the star simulator (default 2)\n"
           "  --environment-unit N    unit identifier of the environment monitor (default 3)\n"
           "  --idle-timeout-s N      close a client that sends nothing for N s (default 60; 0: never)\n"
           "  --request-timeout-ms N  a request begun must be whole, and its reply sent, within N ms (default 5000)\n"
           "  --max-clients N         clients at once on each of the Modbus, star-sensor and control ports\n"
           "                          (default 16; one more takes the place of one idle for 1 s, else is refused)\n"
           "  --rtu                   also serve each instrument over Modbus RTU on its own serial line\n"
           "                          (a pseudo-terminal; the device path is printed)\n"
           "  --rtu-links DIR         --rtu, with the lines also linked as DIR/turntable,\n"
           "                          DIR/star-simulator and DIR/environment (removed on exit)\n"
           "  --telemetry-pty         also send the star sensor's attitude and centroids as telemetry frames\n"
           "                          on a pseudo-terminal (the device path is printed; docs/TELEMETRY.md)\n"
           "  --telemetry-udp H:P     ... and/or as UDP datagrams to H:P; commands are read back on both\n"
           "  --telemetry-format F    the frames' description (default simd-attitude; or a JSON file)\n"
           "Stops on SIGINT or SIGTERM. Exit codes: 0 stopped, 2 bad options or the port is in use.\n";
}

} // namespace starbench::simd
