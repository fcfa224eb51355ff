#include "app/bench_config.h"

#include "app/backend_names.h"

#include "core/json/json_reader.h"
#include "hal/camera/genicam_trigger_names.h"
#include "hal/files/bounded_read.h"

#include "hal/modbus/register_map.h"
#include "hal/sim/sim_profile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QJsonValue>
#include <stdexcept>

namespace starbench::app {
namespace {

constexpr const char *kSchema = "starbench.bench";
constexpr int kVersion = 1;

using json::JsonObjectReader;
using json::Range;

std::string inQuotes(const std::string &text) { return "\"" + text + "\""; }

SimSection readSim(JsonObjectReader r)
{
    SimSection sim;
    if (auto profile = r.optionalString("profile", true))
        sim.profile = *profile;
    sim.seed = r.optionalUnsignedInteger("seed");
    if (std::optional<json::JsonArrayReader> set = r.optionalArray("set")) {
        for (std::size_t i = 0; i < set->size(); ++i) {
            const QJsonValue item = set->at(i);
            if (!item.isString())
                set->fail(i, "a \"key=value\" string", json::describeValue(item));
            const std::string assignment = item.toString().toStdString();
            const auto eq = assignment.find('=');
            if (eq == std::string::npos || eq == 0)
                set->fail(i, "a \"key=value\" string", inQuotes(assignment));
            const std::string key = assignment.substr(0, eq);
            bool known = false;
            for (const hal::sim::ProfileKey &k : hal::sim::profileKeys())
                known = known || k.key == key;
            if (!known)
                set->fail(i, "a parameter of the profile (`starbench profile show default` lists them all)",
                          "an unknown parameter " + key);
            sim.overrides.push_back(assignment);
        }
    }
    r.refuseUnread("one of profile, seed, set");
    return sim;
}

// The optional tuning keys of a Modbus link (hal/modbus/link_config.h): numbers here,
// their ranges are the backend's to check.
void readLinkTuning(JsonObjectReader &r)
{
    for (const char *key : {"response_timeout_ms", "retries", "retry_backoff_ms", "reconnect_backoff_min_ms",
                            "reconnect_backoff_max_ms", "command_timeout_ms"})
        r.optionalInteger(key, Range::between(0, 1e9));
    for (const char *key : {"poll_rate_hz", "stale_after_s", "heartbeat_timeout_s"})
        r.optionalNumber(key);
}

// A Modbus turntable's optional "limits": the travel of this bench (its cabling, its
// fixtures), read as a register map's limits are. Only the turntable has them.
void readBenchLimits(BenchDevice device, JsonObjectReader &r)
{
    const QJsonValue limits = r.take("limits");
    if (limits.isUndefined())
        return;
    if (device != BenchDevice::Turntable)
        r.fail("limits", "no limits (only the turntable has soft limits)", "limits");
    hal::modbus::parseStaticLimits(limits, r.source(), r.pathOf("limits"));
}

// A camera star sensor (docs/CAMERA.md): "source" is a device index or a string (a
// /dev/videoN path, a GStreamer pipeline, a video file, an image-sequence pattern).
// A backend configuration's own check, its error re-keyed to the bench file: "camera
// SOURCE (API): FIELD: expected X, got Y" becomes "FILE: devices.star_sensor.FIELD:
// expected X (camera SOURCE (API)), got Y" (`fallback_key` when it names no field).
template <typename Config>
void validateUnderItsKey(const Config &config, const JsonObjectReader &r, const char *fallback_key)
{
    try {
        config.validate();
    } catch (const json::JsonFieldError &e) {
        r.fail(e.path().empty() ? std::string(fallback_key) : e.path(), e.expected() + " (" + e.source() + ")",
               e.got());
    }
}

CameraBackend readCamera(JsonObjectReader &r)
{
    CameraBackend b;
    hal::CameraConfig &c = b.camera;
    const std::string source_expected = "a device index, /dev/videoN, a pipeline or a file";
    const QJsonValue source = r.require("source", source_expected);
    if (source.isDouble())
        c.device_index = r.integer("source", Range::between(0, 1023));
    else if (source.isString() && !source.toString().isEmpty())
        c.source = source.toString().toStdString();
    else
        r.fail("source", "a device index or a non-empty string", json::describeValue(source));
    if (auto api = r.optionalString("api", true)) {
        try {
            c.api = hal::parseCameraApi(*api, c.device_index ? std::to_string(*c.device_index) : c.source);
        } catch (const std::exception &) {
            r.fail("api", "one of " + hal::knownCameraApis(), inQuotes(*api));
        }
    }
    c.field_of_view_deg = r.number("field_of_view_deg");
    c.exposure_ms = r.optionalNumber("exposure_ms");
    c.gain_e_per_adu = r.optionalNumber("gain_e_per_adu");
    c.width_px = r.optionalInteger("width_px", Range::between(1, 65535, "px"));
    c.height_px = r.optionalInteger("height_px", Range::between(1, 65535, "px"));
    c.exposure_units_per_ms = r.optionalNumber("exposure_units_per_ms");
    c.adc_bits = r.optionalInteger("adc_bits", Range::between(8, 16));
    if (auto temperature = r.optionalNumber("temperature_c"))
        c.temperature_c = *temperature;
    r.refuseUnread("one of source, api, field_of_view_deg, exposure_ms, gain_e_per_adu, width_px, height_px, "
                   "exposure_units_per_ms, adc_bits, temperature_c (docs/CAMERA.md)");
    validateUnderItsKey(c, r, "source");
    return b;
}

// A GenICam camera star sensor (docs/CAMERA.md): "device" is its Aravis id, serial number
// or IP address; the settings are the GenICam features' (each optional but the field of view).
GenicamBackend readGenicam(JsonObjectReader &r)
{
    GenicamBackend b;
    hal::GenicamConfig &c = b.camera;
    c.device = r.string("device", true);
    c.field_of_view_deg = r.number("field_of_view_deg");
    c.exposure_ms = r.optionalNumber("exposure_ms");
    c.gain = r.optionalNumber("gain");
    if (std::optional<JsonObjectReader> k = r.optionalObject("conversion_gain")) {
        hal::GenicamConversionGain g;
        g.e_per_adu = k->number("e_per_adu", Range::above(0.0, "e-/ADU"));
        g.at_gain = k->number("at_gain");
        g.scale = k->choice("gain_scale", hal::kGenicamGainScaleNames);
        k->refuseUnread("one of e_per_adu, at_gain, gain_scale");
        c.conversion_gain = g;
    }
    c.pixel_format = r.optionalString("pixel_format", true);
    if (r.has("region") && !r.raw().value(QLatin1String("region")).isObject())
        r.fail("region", "an object {\"x\", \"y\", \"width\", \"height\"} in sensor pixels",
               json::describeValue(r.raw().value(QLatin1String("region"))));
    if (std::optional<JsonObjectReader> sides = r.optionalObject("region")) {
        hal::GenicamRegion g;
        g.x = sides->optionalInteger("x", Range::between(0, 65535, "px")).value_or(0);
        g.y = sides->optionalInteger("y", Range::between(0, 65535, "px")).value_or(0);
        g.width = sides->integer("width", Range::between(1, 65535, "px"));
        g.height = sides->integer("height", Range::between(1, 65535, "px"));
        sides->refuseUnread("one of x, y, width, height");
        c.region = g;
    }
    c.binning_horizontal = r.optionalInteger("binning_horizontal", Range::between(1, 64));
    c.binning_vertical = r.optionalInteger("binning_vertical", Range::between(1, 64));
    c.frame_rate_hz = r.optionalNumber("frame_rate_hz");
    if (auto trigger = r.optionalChoice("trigger", hal::kGenicamTriggerNames))
        c.trigger = *trigger;
    if (auto line = r.optionalString("trigger_source", true))
        c.trigger_source = *line;
    c.buffer_count = r.optionalInteger("buffer_count", Range::between(2, 256)).value_or(c.buffer_count);
    c.frame_timeout_ms = r.optionalInteger("frame_timeout_ms", Range::between(10, 600000, "ms")).value_or(c.frame_timeout_ms);
    c.packet_size = r.optionalInteger("packet_size", Range::between(576, 16384, "bytes"));
    c.adc_bits = r.optionalInteger("adc_bits", Range::between(8, 16));
    if (auto temperature = r.optionalNumber("temperature_c"))
        c.temperature_c = *temperature;
    r.refuseUnread("one of device, field_of_view_deg, exposure_ms, gain, conversion_gain, pixel_format, region, binning_horizontal, "
                   "binning_vertical, frame_rate_hz, trigger, trigger_source, buffer_count, frame_timeout_ms, "
                   "packet_size, adc_bits, temperature_c (docs/CAMERA.md)");
    validateUnderItsKey(c, r, "device");
    return b;
}

// The backend serves only the star sensor.
void starSensorOnly(BenchDevice device, JsonObjectReader &r, BackendKind kind)
{
    if (device != BenchDevice::StarSensor)
        r.fail("backend", "a backend of the " + std::string(benchDeviceKey(device)) + " (\""
                              + std::string(kBackendNames.name(kind)) + "\" serves only the star sensor)",
               inQuotes(std::string(kBackendNames.name(kind))));
}

DeviceBackend readDevice(BenchDevice device, JsonObjectReader r)
{
    const BackendKind kind = r.choice("backend", kBackendNames);
    auto port_number = [&](int fallback) { return r.optionalInteger("port", Range::between(1, 65535)).value_or(fallback); };
    switch (kind) {
    case BackendKind::Sim:
        if (device == BenchDevice::Turntable && r.has("limits"))
            r.fail("limits", "no limits here (a simulated turntable's soft limits are its profile's: set "
                             "turntable.limits.* in the top-level \"sim\" section)", "limits");
        r.refuseUnread("only \"backend\" (sim devices share one world: set it in the top-level \"sim\" section)");
        return SimBackend{};
    case BackendKind::ModbusTcp: {
        ModbusTcpBackend b;
        b.address = r.string("address", true);
        b.port = port_number(b.port);
        b.unit_id = r.optionalInteger("unit_id", Range::between(0, 255)).value_or(b.unit_id);
        b.register_map = r.string("register_map", true);
        readLinkTuning(r);
        readBenchLimits(device, r);
        r.refuseUnread("one of address, port, unit_id, register_map, the link's tuning keys and, for the "
                       "turntable, limits (docs/MODBUS.md)");
        b.entry = r.raw();
        return b;
    }
    case BackendKind::ModbusRtu: {
        ModbusRtuBackend b;
        b.device = r.string("device", true);
        b.baud = r.optionalInteger("baud", Range::between(50, 4000000)).value_or(b.baud);
        b.unit_id = r.optionalInteger("unit_id", Range::between(1, 247)).value_or(b.unit_id);
        b.register_map = r.string("register_map", true);
        if (auto parity = r.optionalString("parity", true); parity && *parity != "N" && *parity != "E" && *parity != "O")
            r.fail("parity", "one of N, E, O", inQuotes(*parity));
        r.optionalInteger("data_bits", Range::between(5, 8));
        r.optionalInteger("stop_bits", Range::between(1, 2));
        readLinkTuning(r);
        readBenchLimits(device, r);
        r.refuseUnread("one of device, baud, parity, data_bits, stop_bits, unit_id, register_map, the link's "
                       "tuning keys and, for the turntable, limits (docs/MODBUS.md)");
        b.entry = r.raw();
        return b;
    }
    case BackendKind::Simd: {
        starSensorOnly(device, r, kind);
        SimdBackend b;
        if (r.has("address") && r.has("host"))
            r.fail("host", "the address once: \"address\" or \"host\"", "both");
        const char *address_key = r.has("host") ? "host" : "address";
        b.address = r.string(address_key, true);
        b.port = r.integer("port", Range::between(1, 65535));
        b.timeout_ms = r.optionalInteger("timeout_ms", Range::between(1, 600000, "ms")).value_or(b.timeout_ms);
        b.connect_timeout_ms =
            r.optionalInteger("connect_timeout_ms", Range::between(1, 600000, "ms")).value_or(b.connect_timeout_ms);
        r.refuseUnread("one of address (or host), port, timeout_ms, connect_timeout_ms (docs/SENSOR_PROTOCOL.md)");
        return b;
    }
    case BackendKind::Replay: {
        starSensorOnly(device, r, kind);
        ReplayBackend b;
        b.path = r.string("path", true);
        r.refuseUnread("only path");
        return b;
    }
    case BackendKind::Camera:
        starSensorOnly(device, r, kind);
        return readCamera(r);
    case BackendKind::Genicam:
        starSensorOnly(device, r, kind);
        return readGenicam(r);
    case BackendKind::Telemetry: {
        starSensorOnly(device, r, kind);
        TelemetryBackend b;
        b.description = r.string("description", true);
        const std::string transport_expected = "an object {\"kind\": \"serial\"|\"udp\"|\"tcp\", ...} (the link the "
                                               "frames arrive on, docs/TELEMETRY.md)";
        const QJsonValue transport = r.require("transport", transport_expected);
        if (!transport.isObject())
            r.fail("transport", transport_expected, json::describeValue(transport));
        b.transport = hal::telemetry::parseTransport(transport.toObject(), r.source(), r.pathOf("transport"));
        b.timeout_ms = r.optionalInteger("timeout_ms", Range::between(1, 600000, "ms")).value_or(b.timeout_ms);
        b.realtime_priority = r.optionalInteger("realtime_priority", Range::between(1, 99, "")).value_or(0);
        r.refuseUnread("one of description, transport, timeout_ms, realtime_priority (docs/TELEMETRY.md)");
        return b;
    }
    }
    r.fail("backend", kBackendNames.expected(), "value " + std::to_string(static_cast<int>(kind)));
}

} // namespace

std::string_view benchDeviceKey(BenchDevice device)
{
    switch (device) {
    case BenchDevice::Turntable: return "turntable";
    case BenchDevice::StarSimulator: return "star_simulator";
    case BenchDevice::StarSensor: return "star_sensor";
    case BenchDevice::Environment: return "environment";
    }
    return "?";
}

std::string_view backendName(const DeviceBackend &backend)
{
    return kBackendNames.name(static_cast<BackendKind>(backend.index()));
}

const DeviceBackend &BenchConfig::device(BenchDevice which) const
{
    switch (which) {
    case BenchDevice::Turntable: return turntable;
    case BenchDevice::StarSimulator: return star_simulator;
    case BenchDevice::StarSensor: return star_sensor;
    case BenchDevice::Environment: break;
    }
    return environment;
}

bool BenchConfig::anyOnSim() const
{
    for (BenchDevice d : kBenchDevices)
        if (std::holds_alternative<SimBackend>(device(d)))
            return true;
    return false;
}

BenchConfig parseBenchConfig(const QByteArray &json, const std::string &source)
{
    JsonObjectReader top = json::parseJsonObject(std::string_view(json.constData(), std::size_t(json.size())), source);
    const QJsonValue schema = top.require("schema", inQuotes(kSchema) + " (a bench configuration starts with it)");
    if (schema.toString() != QLatin1String(kSchema))
        top.fail("schema", inQuotes(kSchema), json::describeValue(schema));
    const int version = top.integer("version", Range::between(0, 1000000));
    if (version != kVersion)
        top.fail("version", std::to_string(kVersion) + " (the version this build reads)", std::to_string(version));

    BenchConfig config;
    config.source = source;
    config.description = top.optionalString("description").value_or("");
    config.device_test = top.optionalBoolean("device_test").value_or(false);
    if (std::optional<JsonObjectReader> sim = top.optionalObject("sim"))
        config.sim = readSim(std::move(*sim));
    if (std::optional<JsonObjectReader> range = top.optionalObject("star_magnitude_range")) {
        const Range magnitudes = Range::between(-30.0, 30.0, "mag");
        hal::MagnitudeRange stated{range->number("brightest", magnitudes), range->number("faintest", magnitudes)};
        if (!(stated.brightest < stated.faintest))
            range->fail("faintest", "a magnitude above brightest " + json::formatNumber(stated.brightest)
                                        + " (fainter is larger)",
                        json::formatNumber(stated.faintest));
        range->refuseUnread("one of brightest, faintest");
        config.star_magnitude_range = stated;
    }

    JsonObjectReader devices = top.object("devices", "it names the backend of each device");
    for (BenchDevice d : kBenchDevices) {
        const std::string key(benchDeviceKey(d));
        DeviceBackend backend = readDevice(d, devices.object(key, "every device needs a backend"));
        switch (d) {
        case BenchDevice::Turntable: config.turntable = std::move(backend); break;
        case BenchDevice::StarSimulator: config.star_simulator = std::move(backend); break;
        case BenchDevice::StarSensor: config.star_sensor = std::move(backend); break;
        case BenchDevice::Environment: config.environment = std::move(backend); break;
        }
    }
    devices.refuseUnread("one of turntable, star_simulator, star_sensor, environment");
    top.refuseUnread("one of schema, version, description, device_test, star_magnitude_range, sim, devices");
    return config;
}

QStringList shippedBenchNames()
{
    QStringList names;
    for (const QFileInfo &f : QDir(QStringLiteral(":/benches")).entryInfoList({QStringLiteral("*.json")}, QDir::Files))
        names << f.completeBaseName();
    return names;
}

BenchConfig loadBenchConfig(const QString &name_or_path)
{
    const bool is_path = name_or_path.contains(QLatin1Char('/')) || name_or_path.endsWith(QLatin1String(".json"));
    QByteArray json;
    if (is_path) {
        try {  // bounded, regular files only: never /dev/zero or a FIFO
            json = QByteArray::fromStdString(files::readBoundedFile(name_or_path.toStdString(), "bench configuration"));
        } catch (const files::FileReadError &e) {
            throw std::invalid_argument(e.what());
        }
    } else {
        QFile file(QStringLiteral(":/benches/%1.json").arg(name_or_path));
        if (!file.open(QIODevice::ReadOnly))
            throw std::invalid_argument("unknown bench configuration \"" + name_or_path.toStdString() + "\" (shipped: "
                                        + shippedBenchNames().join(QStringLiteral(", ")).toStdString()
                                        + "; or give the path of a JSON file)");
        json = file.readAll();
    }
    const std::string source = is_path ? name_or_path.toStdString() : "bench " + name_or_path.toStdString();
    BenchConfig config = parseBenchConfig(json, source);
    if (is_path)
        config.directory = QFileInfo(name_or_path).absolutePath().toStdString();
    return config;
}

} // namespace starbench::app
