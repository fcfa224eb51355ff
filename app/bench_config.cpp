#include "app/bench_config.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include "hal/modbus/register_map.h"
#include "hal/sim/sim_profile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <cmath>
#include <set>
#include <stdexcept>

namespace starbench::app {
namespace {

constexpr const char *kSchema = "starbench.bench";
constexpr int kVersion = 1;
constexpr const char *kKnownBackends = "sim, modbus-tcp, modbus-rtu, simd, replay, camera, telemetry, genicam";

std::string typeOf(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Bool: return "true/false";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    default: return "null";
    }
}

// Reads the fields of one JSON object by name, each checked for its type; finish()
// refuses any field that was not read. Errors are "<source>: <path>.<key>: <why>".
class ObjectReader {
public:
    ObjectReader(QJsonObject object, const std::string &source, std::string path)
        : object_(std::move(object)), source_(source), path_(std::move(path))
    {
    }

    std::string field(const std::string &key) const { return path_.empty() ? key : path_ + "." + key; }
    [[noreturn]] void fail(const std::string &key, const std::string &why) const
    {
        throw std::invalid_argument(source_ + ": " + field(key) + ": " + why);
    }
    bool has(const char *key) const { return object_.contains(QLatin1String(key)); }

    // The value of a field, or an undefined value when it is absent (then an error if required).
    QJsonValue take(const char *key, bool required, const std::string &missing_hint = {})
    {
        read_.insert(QString::fromLatin1(key));
        const QJsonValue v = object_.value(QLatin1String(key));
        if (v.isUndefined() && required)
            fail(key, "missing" + (missing_hint.empty() ? std::string() : " (" + missing_hint + ")"));
        return v;
    }

    std::optional<std::string> text(const char *key, bool required)
    {
        const QJsonValue v = take(key, required);
        if (v.isUndefined())
            return std::nullopt;
        if (!v.isString())
            fail(key, "must be a string, got " + typeOf(v));
        if (v.toString().isEmpty())
            fail(key, "must not be empty");
        return v.toString().toStdString();
    }

    std::optional<double> whole(const char *key, bool required, double min_value, double max_value)
    {
        const QJsonValue v = take(key, required);
        if (v.isUndefined())
            return std::nullopt;
        if (!v.isDouble())
            fail(key, "must be a whole number, got " + typeOf(v));
        const double x = v.toDouble();
        if (x != std::floor(x))
            fail(key, "must be a whole number, got " + QString::number(x).toStdString());
        if (x < min_value || x > max_value)
            fail(key, QString::number(x, 'g', 17).toStdString() + " is outside " + QString::number(min_value).toStdString()
                          + " .. " + QString::number(max_value, 'g', 17).toStdString());
        return x;
    }

    std::optional<double> number(const char *key, bool required)
    {
        const QJsonValue v = take(key, required);
        if (v.isUndefined())
            return std::nullopt;
        if (!v.isDouble())
            fail(key, "must be a number, got " + typeOf(v));
        return v.toDouble();
    }

    int integer(const char *key, bool required, int min_value, int max_value, int fallback)
    {
        const std::optional<double> v = whole(key, required, min_value, max_value);
        return v ? static_cast<int>(*v) : fallback;
    }

    QJsonObject object(const char *key, bool required, const std::string &missing_hint = {})
    {
        const QJsonValue v = take(key, required, missing_hint);
        if (v.isUndefined())
            return {};
        if (!v.isObject())
            fail(key, "must be an object, got " + typeOf(v));
        return v.toObject();
    }

    // Refuses the fields no one read; `hint` explains where they belong.
    void finish(const std::string &hint) const
    {
        for (auto it = object_.begin(); it != object_.end(); ++it)
            if (!read_.count(it.key()))
                fail(it.key().toStdString(), "unknown field" + (hint.empty() ? std::string() : " (" + hint + ")"));
    }

private:
    QJsonObject object_;
    std::string source_;
    std::string path_;
    std::set<QString> read_;
};

SimSection readSim(const QJsonObject &object, const std::string &source)
{
    ObjectReader r(object, source, "sim");
    SimSection sim;
    if (auto profile = r.text("profile", false))
        sim.profile = *profile;
    if (auto seed = r.whole("seed", false, 0.0, 9007199254740992.0))
        sim.seed = static_cast<std::uint64_t>(*seed);
    const QJsonValue set = r.take("set", false);
    if (!set.isUndefined()) {
        if (!set.isArray())
            r.fail("set", "must be an array of \"key=value\" strings, got " + typeOf(set));
        const QJsonArray items = set.toArray();
        for (qsizetype i = 0; i < items.size(); ++i) {
            const std::string where = "set[" + std::to_string(i) + "]";
            if (!items[i].isString())
                r.fail(where, "must be a \"key=value\" string, got " + typeOf(items[i]));
            const std::string assignment = items[i].toString().toStdString();
            const auto eq = assignment.find('=');
            if (eq == std::string::npos || eq == 0)
                r.fail(where, "expects key=value, got \"" + assignment + "\"");
            const std::string key = assignment.substr(0, eq);
            bool known = false;
            for (const hal::sim::ProfileKey &k : hal::sim::profileKeys())
                known = known || k.key == key;
            if (!known)
                r.fail(where, "unknown parameter " + key + " (`starbench profile show default` lists them all)");
            sim.overrides.push_back(assignment);
        }
    }
    r.finish("known: profile, seed, set");
    return sim;
}

// The optional tuning keys of a Modbus link (hal/modbus/link_config.h): numbers here,
// their ranges are the backend's to check.
void readLinkTuning(ObjectReader &r)
{
    for (const char *key : {"response_timeout_ms", "retries", "retry_backoff_ms", "reconnect_backoff_min_ms",
                            "reconnect_backoff_max_ms", "command_timeout_ms"})
        r.whole(key, false, 0.0, 1e9);
    for (const char *key : {"poll_rate_hz", "stale_after_s", "heartbeat_timeout_s"})
        r.number(key, false);
}

// A Modbus turntable's optional "limits": the travel of this bench (its cabling, its
// fixtures), read as a register map's limits are. Only the turntable has them.
void readBenchLimits(BenchDevice device, ObjectReader &r, const std::string &source)
{
    const QJsonValue limits = r.take("limits", false);
    if (limits.isUndefined())
        return;
    if (device != BenchDevice::Turntable)
        r.fail("limits", "only the turntable has soft limits");
    hal::modbus::parseStaticLimits(limits, source, r.field("limits"));
}

// A camera star sensor (docs/CAMERA.md): "source" is a device index or a string (a
// /dev/videoN path, a GStreamer pipeline, a video file, an image-sequence pattern).
// A backend configuration's own check, its message re-keyed to the bench file: "camera
// SOURCE (API): FIELD: why" becomes "devices.star_sensor.FIELD: camera SOURCE (API): why"
// (`fallback_key` when the message names no field).
template <typename Config>
void validateUnderItsKey(const Config &config, const ObjectReader &r, const char *fallback_key)
{
    try {
        config.validate();
    } catch (const std::invalid_argument &e) {
        const std::string text = e.what();
        const std::string prefix = config.describe() + ": ";
        const std::string rest = text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
        const auto colon = rest.find(": ");
        if (colon == std::string::npos)
            r.fail(fallback_key, text);
        r.fail(rest.substr(0, colon), config.describe() + ": " + rest.substr(colon + 2));
    }
}

CameraBackend readCamera(ObjectReader &r)
{
    CameraBackend b;
    hal::CameraConfig &c = b.camera;
    const QJsonValue source = r.take("source", true, "a device index, /dev/videoN, a pipeline or a file");
    if (source.isDouble())
        c.device_index = r.integer("source", true, 0, 1023, 0);
    else if (source.isString() && !source.toString().isEmpty())
        c.source = source.toString().toStdString();
    else
        r.fail("source", "must be a device index or a non-empty string, got " + typeOf(source));
    if (auto api = r.text("api", false)) {
        try {
            c.api = hal::parseCameraApi(*api, c.device_index ? std::to_string(*c.device_index) : c.source);
        } catch (const std::exception &e) {
            r.fail("api", e.what());
        }
    }
    c.field_of_view_deg = *r.number("field_of_view_deg", true);
    c.exposure_ms = r.number("exposure_ms", false);
    c.gain_e_per_adu = r.number("gain_e_per_adu", false);
    if (auto width = r.whole("width_px", false, 1, 65535))
        c.width_px = static_cast<int>(*width);
    if (auto height = r.whole("height_px", false, 1, 65535))
        c.height_px = static_cast<int>(*height);
    c.exposure_units_per_ms = r.number("exposure_units_per_ms", false);
    if (auto bits = r.whole("adc_bits", false, 8, 16))
        c.adc_bits = static_cast<int>(*bits);
    if (auto temperature = r.number("temperature_c", false))
        c.temperature_c = *temperature;
    r.finish("camera takes source, api, field_of_view_deg, exposure_ms, gain_e_per_adu, width_px, height_px, "
             "exposure_units_per_ms, adc_bits, temperature_c (docs/CAMERA.md)");
    validateUnderItsKey(c, r, "source");
    return b;
}

// A GenICam camera star sensor (docs/CAMERA.md): "device" is its Aravis id, serial number
// or IP address; the settings are the GenICam features' (each optional but the field of view).
GenicamBackend readGenicam(ObjectReader &r)
{
    GenicamBackend b;
    hal::GenicamConfig &c = b.camera;
    c.device = *r.text("device", true);
    c.field_of_view_deg = *r.number("field_of_view_deg", true);
    c.exposure_ms = r.number("exposure_ms", false);
    c.gain = r.number("gain", false);
    c.pixel_format = r.text("pixel_format", false);
    const QJsonValue region = r.take("region", false);
    if (!region.isUndefined()) {
        if (!region.isObject())
            r.fail("region", "must be an object {\"x\", \"y\", \"width\", \"height\"} in sensor pixels, got " + typeOf(region));
        hal::GenicamRegion g;
        const QJsonObject sides = region.toObject();
        const auto side = [&](const char *key, bool required, double min) {
            const QJsonValue v = sides.value(QLatin1String(key));
            if (v.isUndefined()) {
                if (required)
                    r.fail(std::string("region.") + key, "missing");
                return 0;
            }
            if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || v.toDouble() < min || v.toDouble() > 65535)
                r.fail(std::string("region.") + key, "must be a whole number in " + QString::number(min).toStdString()
                                                         + " .. 65535, got " + (v.isDouble() ? QString::number(v.toDouble()).toStdString() : typeOf(v)));
            return static_cast<int>(v.toDouble());
        };
        g.x = side("x", false, 0);
        g.y = side("y", false, 0);
        g.width = side("width", true, 1);
        g.height = side("height", true, 1);
        for (auto it = sides.begin(); it != sides.end(); ++it)
            if (it.key() != QLatin1String("x") && it.key() != QLatin1String("y") && it.key() != QLatin1String("width")
                && it.key() != QLatin1String("height"))
                r.fail("region." + it.key().toStdString(), "unknown field (region takes x, y, width, height)");
        c.region = g;
    }
    if (auto h = r.whole("binning_horizontal", false, 1, 64))
        c.binning_horizontal = static_cast<int>(*h);
    if (auto v = r.whole("binning_vertical", false, 1, 64))
        c.binning_vertical = static_cast<int>(*v);
    c.frame_rate_hz = r.number("frame_rate_hz", false);
    if (auto trigger = r.text("trigger", false)) {
        const std::optional<hal::GenicamTrigger> t = hal::genicamTriggerFromName(*trigger);
        if (!t)
            r.fail("trigger", "unknown trigger \"" + *trigger + "\" (known: free-run, software, hardware)");
        c.trigger = *t;
    }
    if (auto line = r.text("trigger_source", false))
        c.trigger_source = *line;
    c.buffer_count = r.integer("buffer_count", false, 2, 256, c.buffer_count);
    c.frame_timeout_ms = r.integer("frame_timeout_ms", false, 10, 600000, c.frame_timeout_ms);
    if (auto size = r.whole("packet_size", false, 576, 16384))
        c.packet_size = static_cast<int>(*size);
    if (auto bits = r.whole("adc_bits", false, 8, 16))
        c.adc_bits = static_cast<int>(*bits);
    if (auto temperature = r.number("temperature_c", false))
        c.temperature_c = *temperature;
    r.finish("genicam takes device, field_of_view_deg, exposure_ms, gain, pixel_format, region, binning_horizontal, "
             "binning_vertical, frame_rate_hz, trigger, trigger_source, buffer_count, frame_timeout_ms, packet_size, "
             "adc_bits, temperature_c (docs/CAMERA.md)");
    validateUnderItsKey(c, r, "device");
    return b;
}

DeviceBackend readDevice(BenchDevice device, const QJsonObject &object, const std::string &source)
{
    ObjectReader r(object, source, "devices." + std::string(benchDeviceKey(device)));
    const std::string backend = *r.text("backend", true);
    auto port_number = [&](bool required, int fallback) { return r.integer("port", required, 1, 65535, fallback); };
    if (backend == "sim") {
        if (device == BenchDevice::Turntable && r.has("limits"))
            r.fail("limits", "a simulated turntable's soft limits are its profile's: set turntable.limits.* in the "
                             "top-level \"sim\" section");
        r.finish("sim devices share one world: set it in the top-level \"sim\" section");
        return SimBackend{};
    }
    if (backend == "modbus-tcp") {
        ModbusTcpBackend b;
        b.address = *r.text("address", true);
        b.port = port_number(false, b.port);
        b.unit_id = r.integer("unit_id", false, 0, 255, b.unit_id);
        b.register_map = *r.text("register_map", true);
        readLinkTuning(r);
        readBenchLimits(device, r, source);
        r.finish("modbus-tcp takes address, port, unit_id, register_map, the link's tuning keys and, for the "
                 "turntable, limits (docs/MODBUS.md)");
        b.entry = object;
        return b;
    }
    if (backend == "modbus-rtu") {
        ModbusRtuBackend b;
        b.device = *r.text("device", true);
        b.baud = r.integer("baud", false, 50, 4000000, b.baud);
        b.unit_id = r.integer("unit_id", false, 1, 247, b.unit_id);
        b.register_map = *r.text("register_map", true);
        if (auto parity = r.text("parity", false); parity && *parity != "N" && *parity != "E" && *parity != "O")
            r.fail("parity", "must be N, E or O, got \"" + *parity + "\"");
        r.integer("data_bits", false, 5, 8, 8);
        r.integer("stop_bits", false, 1, 2, 1);
        readLinkTuning(r);
        readBenchLimits(device, r, source);
        r.finish("modbus-rtu takes device, baud, parity, data_bits, stop_bits, unit_id, register_map, the link's "
                 "tuning keys and, for the turntable, limits (docs/MODBUS.md)");
        b.entry = object;
        return b;
    }
    if (backend == "simd" || backend == "replay") {
        if (device != BenchDevice::StarSensor)
            r.fail("backend", "\"" + backend + "\" serves only the star sensor");
        if (backend == "simd") {
            SimdBackend b;
            if (r.has("address") && r.has("host"))
                r.fail("host", "give the address once: \"address\" or \"host\"");
            const char *address_key = r.has("host") ? "host" : "address";
            b.address = *r.text(address_key, true);
            b.port = port_number(true, b.port);
            b.timeout_ms = r.integer("timeout_ms", false, 1, 600000, b.timeout_ms);
            b.connect_timeout_ms = r.integer("connect_timeout_ms", false, 1, 600000, b.connect_timeout_ms);
            r.finish("simd takes address (or host), port, timeout_ms, connect_timeout_ms (docs/SENSOR_PROTOCOL.md)");
            return b;
        }
        ReplayBackend b;
        b.path = *r.text("path", true);
        r.finish("replay takes path");
        return b;
    }
    if (backend == "camera") {
        if (device != BenchDevice::StarSensor)
            r.fail("backend", "\"camera\" serves only the star sensor");
        return readCamera(r);
    }
    if (backend == "genicam") {
        if (device != BenchDevice::StarSensor)
            r.fail("backend", "\"genicam\" serves only the star sensor");
        return readGenicam(r);
    }
    if (backend == "telemetry") {
        if (device != BenchDevice::StarSensor)
            r.fail("backend", "\"telemetry\" serves only the star sensor");
        TelemetryBackend b;
        b.description = *r.text("description", true);
        const QJsonValue transport = r.take("transport", true, "the link the frames arrive on (docs/TELEMETRY.md)");
        if (!transport.isObject())
            r.fail("transport", "must be an object {\"kind\": \"serial\"|\"udp\"|\"tcp\", ...}, got " + typeOf(transport));
        b.transport = hal::telemetry::parseTransport(transport.toObject(), source, r.field("transport"));
        b.timeout_ms = r.integer("timeout_ms", false, 1, 600000, b.timeout_ms);
        r.finish("telemetry takes description, transport, timeout_ms (docs/TELEMETRY.md)");
        return b;
    }
    r.fail("backend", "unknown backend \"" + backend + "\" (known: " + kKnownBackends + ")");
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
    static constexpr std::string_view names[] = {"sim",    "modbus-tcp", "modbus-rtu", "simd",
                                                 "replay", "camera",     "telemetry",  "genicam"};
    return names[backend.index()];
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
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument(source + ": not valid JSON at offset " + std::to_string(error.offset) + ": "
                                    + error.errorString().toStdString());
    if (!doc.isObject())
        throw std::invalid_argument(source + ": the top level must be a JSON object");
    files::rejectDuplicateJsonKeys(std::string_view(json.constData(), std::size_t(json.size())), source);
    ObjectReader top(doc.object(), source, "");
    const QJsonValue schema =
        top.take("schema", true, std::string("a bench configuration starts with \"schema\": \"") + kSchema + "\"");
    if (schema.toString() != QLatin1String(kSchema))
        top.fail("schema", std::string("must be \"") + kSchema + "\", got "
                               + (schema.isString() ? "\"" + schema.toString().toStdString() + "\"" : typeOf(schema)));
    const int version = top.integer("version", true, 0, 1000000, 0);
    if (version != kVersion)
        top.fail("version", std::to_string(version) + " is not supported (this build reads version "
                                + std::to_string(kVersion) + ")");

    BenchConfig config;
    config.source = source;
    const QJsonValue description = top.take("description", false);
    if (!description.isUndefined() && !description.isString())
        top.fail("description", "must be a string, got " + typeOf(description));
    config.description = description.toString().toStdString();
    const QJsonValue device_test = top.take("device_test", false);
    if (!device_test.isUndefined() && !device_test.isBool())
        top.fail("device_test", "must be true or false, got " + typeOf(device_test));
    config.device_test = device_test.toBool(false);
    if (top.has("sim"))
        config.sim = readSim(top.object("sim", true), source);

    const QJsonObject devices = top.object("devices", true, "it names the backend of each device");
    ObjectReader dev(devices, source, "devices");
    for (BenchDevice d : kBenchDevices) {
        const std::string key(benchDeviceKey(d));
        const QJsonObject device = dev.object(key.c_str(), true, "every device needs a backend");
        DeviceBackend backend = readDevice(d, device, source);
        switch (d) {
        case BenchDevice::Turntable: config.turntable = std::move(backend); break;
        case BenchDevice::StarSimulator: config.star_simulator = std::move(backend); break;
        case BenchDevice::StarSensor: config.star_sensor = std::move(backend); break;
        case BenchDevice::Environment: config.environment = std::move(backend); break;
        }
    }
    dev.finish("known devices: turntable, star_simulator, star_sensor, environment");
    top.finish("known: schema, version, description, device_test, sim, devices");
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
