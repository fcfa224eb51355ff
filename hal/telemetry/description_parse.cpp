// The frame-description reader: every key is read by core/json's strict reader where it is
// used, so each error has the one shape ("FILE: fields[2].type: expected one of u8, ...,
// got \"u24\""); the layout (fields inside the frame, clear of the sync word and the check)
// is checked as the description is read.
#include "hal/telemetry/frame_description.h"

#include "hal/telemetry/description_reader.h"

#include "hal/files/bounded_read.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <cmath>
#include <set>
#include <stdexcept>

namespace starbench::hal::telemetry {

std::size_t scalarSize(ScalarType t)
{
    switch (t) {
    case ScalarType::U8: case ScalarType::I8: return 1;
    case ScalarType::U16: case ScalarType::I16: return 2;
    case ScalarType::U32: case ScalarType::I32: case ScalarType::F32: return 4;
    case ScalarType::U64: case ScalarType::I64: case ScalarType::F64: return 8;
    }
    return 1;
}
bool scalarSigned(ScalarType t)
{
    return t == ScalarType::I8 || t == ScalarType::I16 || t == ScalarType::I32 || t == ScalarType::I64;
}
bool scalarFloat(ScalarType t) { return t == ScalarType::F32 || t == ScalarType::F64; }

bool Command::has_parameter() const
{
    for (const CommandPart &p : parts)
        if (p.kind == CommandPart::Kind::Parameter)
            return true;
    return false;
}

const Field *FrameDescription::field(const std::string &wanted) const
{
    for (const Field &f : fields)
        if (f.name == wanted)
            return &f;
    return nullptr;
}

namespace {

using description::JsonObjectReader;
using json::Range;

// A field's bytes after the sync word and inside `room` (the shortest frame before its
// check, or one star entry).
void checkInside(const JsonObjectReader &r, std::size_t at, std::size_t size, std::size_t sync, std::size_t room,
                 const std::string &room_what)
{
    if (at < sync)
        r.fail("at", "a place after the " + std::to_string(sync) + "-byte sync word", std::to_string(at));
    if (at + size > room)
        r.fail("at", "the field's " + std::to_string(size) + " bytes within the " + std::to_string(room) + " bytes "
                         + room_what,
               std::to_string(at));
}

std::size_t unsignedOf(int value) { return static_cast<std::size_t>(value); }

void readDetector(JsonObjectReader r, Detector &detector)
{
    r.refuseUnknown({"width_px", "height_px", "field_of_view_deg"});
    detector.width_px = r.integer("width_px", Range::between(1, 65535, "px"));
    detector.height_px = r.integer("height_px", Range::between(1, 65535, "px"));
    detector.field_of_view_deg = r.number("field_of_view_deg", Range::between(1e-3, 179.0, "deg"));
}

void readLengthField(JsonObjectReader r, Framing &framing, ByteOrder order)
{
    r.refuseUnknown({"at", "type", "byte_order", "bits", "adds", "min", "max"});
    framing.length_at = unsignedOf(r.integer("at", Range::between(0, 65535)));
    const ScalarType t = description::scalarType(r, "type");
    if (scalarFloat(t) || scalarSize(t) > 4)
        r.fail("type", "an integer of 8 to 32 bits", "\"" + r.raw().value(QLatin1String("type")).toString().toStdString() + "\"");
    framing.length_scalar = description::scalar(r, t, order);
    framing.length_adds = r.optionalInteger("adds", Range::between(-65535, 65535)).value_or(0);
    framing.max_length = unsignedOf(r.integer("max", Range::between(1, 65535)));
    framing.min_length = unsignedOf(r.optionalInteger("min", Range::between(1, double(framing.max_length)))
                                    .value_or(static_cast<int>(framing.length_at + scalarSize(t))));
    if (framing.length_at < framing.sync.size() || framing.length_at + scalarSize(t) > framing.min_length)
        r.fail("at", "the length field after the sync word and within the shortest frame ("
                         + std::to_string(framing.min_length) + " bytes)",
               std::to_string(framing.length_at));
}

void readFraming(JsonObjectReader r, Framing &framing, ByteOrder order)
{
    r.refuseUnknown({"sync", "length", "escape"});
    framing.sync = description::bytes(r, "sync");
    if (framing.sync.size() > 8)
        r.fail("sync", "1 to 8 bytes", std::to_string(framing.sync.size()) + " bytes");
    const QJsonValue length = r.require("length", "the frame's length in bytes or its length field");
    if (length.isDouble()) {
        framing.fixed_length = unsignedOf(r.integer("length", Range::between(1, 65535)));
        if (framing.fixed_length <= framing.sync.size())
            r.fail("length", "more than the sync word's " + std::to_string(framing.sync.size()) + " bytes",
                   std::to_string(framing.fixed_length));
        framing.min_length = framing.max_length = framing.fixed_length;
    } else {
        readLengthField(r.object("length"), framing, order);
    }
    if (std::optional<JsonObjectReader> escape = r.optionalObject("escape")) {
        escape->refuseUnknown({"marker", "xor"});
        const auto marker = description::bytes(*escape, "marker");
        const auto x = description::bytes(*escape, "xor");
        if (marker.size() != 1)
            escape->fail("marker", "one byte", std::to_string(marker.size()) + " bytes");
        if (x.size() != 1 || x[0] == 0)
            escape->fail("xor", "one non-zero byte", std::to_string(x.size()) + " bytes");
        framing.escape_marker = marker[0];
        framing.escape_xor = x[0];
    }
}

FrameCheck readCheck(JsonObjectReader r, const Framing &framing, ByteOrder order)
{
    FrameCheck check = description::frameCheck(r, false, order);
    if (check.to_from_end > check.at_from_end)
        r.fail("to", "a covered range that ends at or before the check value (at " + std::to_string(check.at_from_end) + ")",
               std::to_string(check.to_from_end));
    const auto shortest = static_cast<std::ptrdiff_t>(framing.min_length);
    if (shortest + check.at_from_end < static_cast<std::ptrdiff_t>(framing.sync.size())
        || shortest + check.to_from_end <= static_cast<std::ptrdiff_t>(check.from))
        r.fail("from", "a covered range inside the shortest frame (" + std::to_string(framing.min_length) + " bytes)",
               std::to_string(check.from));
    return check;
}

// The field named by `key`, of the kind asked for.
const Field &namedField(const FrameDescription &d, JsonObjectReader &r, std::string_view key, bool quaternion)
{
    const std::string name = r.string(key, true);
    const Field *f = d.field(name);
    if (!f)
        r.fail(key, "the name of a field", "\"" + name + "\"");
    if (f->quaternion != quaternion)
        r.fail(key, quaternion ? "a quaternion field" : "a number field", "\"" + name + "\"");
    return *f;
}

StarBlock readStars(JsonObjectReader r, const FrameDescription &d, ByteOrder order)
{
    r.refuseUnknown({"count", "at", "stride", "max", "fields"});
    StarBlock b;
    const Field &count = namedField(d, r, "count", false);
    b.count_field = count.name;
    if (scalarFloat(count.scalar.type))
        r.fail("count", "an integer field", "\"" + b.count_field + "\"");
    b.at = unsignedOf(r.integer("at", Range::between(0, 65535)));
    b.stride = unsignedOf(r.integer("stride", Range::between(1, 4096)));
    b.max_stars = unsignedOf(r.integer("max", Range::between(1, 1024)));
    const json::JsonArrayReader fields = r.array("fields");
    if (fields.empty())
        r.fail("fields", "a non-empty array of fields", "an empty array");
    std::set<std::string> star_names;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        JsonObjectReader entry = fields.object(i);
        Field f = description::field(entry, star_names, order);
        if (f.quaternion)
            entry.fail("type", "a number type", "\"quaternion\"");
        checkInside(entry, f.at, scalarSize(f.scalar.type), 0, b.stride, "of one star entry (stride)");
        b.fields.push_back(std::move(f));
    }
    for (const char *required : {"x_px", "y_px"})
        if (!star_names.count(required))
            r.fail("fields", std::string("a field named ") + required, "none");
    const std::size_t end = b.at + b.stride * b.max_stars;
    const std::size_t room = d.check ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(d.framing.max_length)
                                                                 + d.check->at_from_end)
                                     : d.framing.max_length;
    if (b.at < d.framing.sync.size() || end > room)
        r.fail("at", "a block of max * stride = " + std::to_string(b.stride * b.max_stars)
                         + " bytes after the sync word and before the check of the longest frame ("
                         + std::to_string(room) + " bytes)",
               std::to_string(b.at));
    return b;
}

void readValid(JsonObjectReader r, const FrameDescription &d, AttitudeMapping &a)
{
    r.refuseUnknown({"field", "in"});
    a.valid_field = namedField(d, r, "field", false).name;
    const json::JsonArrayReader in = r.array("in");
    if (in.empty())
        r.fail("in", "a non-empty array of values (names or numbers)", "an empty array");
    for (std::size_t i = 0; i < in.size(); ++i) {
        const QJsonValue v = in.at(i);
        if (v.isString())
            a.valid_values.push_back(v.toString().toStdString());
        else if (v.isDouble() && v.toDouble() == std::floor(v.toDouble()))
            a.valid_values.push_back(std::to_string(static_cast<long long>(v.toDouble())));
        else
            in.fail(i, "a name or a whole number", json::describeValue(v));
    }
}

void readTime(JsonObjectReader r, const FrameDescription &d, AttitudeMapping &a)
{
    r.refuseUnknown({"counter", "rate_hz", "seconds", "subseconds", "per_second", "latency_s", "latency_exposures"});
    a.latency_s = r.optionalNumber("latency_s", Range::between(0.0, 60.0, "s")).value_or(0.0);
    a.latency_exposures = r.optionalNumber("latency_exposures", Range::between(0.0, 10.0)).value_or(0.0);
    if (r.has("counter")) {
        const Field &c = namedField(d, r, "counter", false);
        a.counter = c.name;
        if (scalarFloat(c.scalar.type) || scalarSigned(c.scalar.type))
            r.fail("counter", "an unsigned integer field", "\"" + a.counter + "\"");
        a.counter_rate_hz = r.number("rate_hz", Range::between(1e-6, 1e12, "Hz"));
        for (const char *k : {"seconds", "subseconds", "per_second"})
            if (r.has(k))
                r.fail(k, "a counter or seconds and subseconds, not both", "both");
        return;
    }
    a.seconds = namedField(d, r, "seconds", false).name;
    if (r.has("subseconds")) {
        a.subseconds = namedField(d, r, "subseconds", false).name;
        a.subseconds_per_second = r.number("per_second", Range::between(1.0, 1e18));
    }
    if (r.has("rate_hz"))
        r.fail("rate_hz", "a rate only with a counter", "one");
}

void readAttitude(JsonObjectReader r, const FrameDescription &d, AttitudeMapping &a)
{
    r.refuseUnknown({"quaternion", "star_count", "valid", "time"});
    a.quaternion = namedField(d, r, "quaternion", true).name;
    if (r.has("star_count"))
        a.star_count = namedField(d, r, "star_count", false).name;
    if (std::optional<JsonObjectReader> valid = r.optionalObject("valid"))
        readValid(*valid, d, a);
    if (std::optional<JsonObjectReader> time = r.optionalObject("time"))
        readTime(*time, d, a);
}

// One part of a command's frame: fixed bytes, the value, or a check of the bytes before it.
CommandPart readCommandPart(JsonObjectReader r, std::size_t &command_length, ByteOrder order)
{
    CommandPart part;
    const int kinds = int(r.has("bytes")) + int(r.has("value")) + int(r.has("check"));
    if (kinds != 1)
        r.failHere("exactly one of \"bytes\", \"value\", \"check\"", std::to_string(kinds));
    if (r.has("bytes")) {
        r.refuseUnknown({"bytes"});
        part.bytes = description::bytes(r, "bytes");
        command_length += part.bytes.size();
    } else if (r.has("value")) {
        r.refuseUnknown({"value", "byte_order", "scale", "offset", "names"});
        part.kind = CommandPart::Kind::Parameter;
        part.scalar = description::scalar(r, description::scalarType(r, "value"), order);
        if (std::optional<JsonObjectReader> names = r.optionalObject("names")) {
            for (const QString &name : names->raw().keys()) {
                const std::string key = name.toStdString();
                const double v = names->number(key);
                if (v != std::floor(v))
                    names->fail(key, "a whole number", json::formatNumber(v));
                part.names[key] = static_cast<std::int64_t>(v);
            }
        }
        command_length += scalarSize(part.scalar.type);
    } else {
        part.kind = CommandPart::Kind::Check;
        JsonObjectReader check = r.object("check");
        part.check = description::frameCheck(check, true, order);
        if (part.check.from >= command_length)
            check.fail("from", "a start before this part (" + std::to_string(command_length) + ")",
                       std::to_string(part.check.from));
        command_length += part.check.spec.size_bytes();
    }
    return part;
}

Command readCommand(JsonObjectReader r, const std::string &name, ByteOrder order)
{
    r.refuseUnknown({"frame", "range", "initial"});
    Command cmd;
    cmd.name = name;
    const json::JsonArrayReader frame = r.array("frame");
    if (frame.empty())
        r.fail("frame", "a non-empty array of parts", "an empty array");
    std::size_t command_length = 0;
    int parameters = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) {
        cmd.parts.push_back(readCommandPart(frame.object(i), command_length, order));
        parameters += cmd.parts.back().kind == CommandPart::Kind::Parameter ? 1 : 0;
    }
    if (parameters > 1)
        r.fail("frame", "at most one value", std::to_string(parameters));
    const bool needs_parameter = name != "reset";
    if (needs_parameter != (parameters == 1))
        r.fail("frame", needs_parameter ? "one value part" : "no value part (reset takes none)",
               std::to_string(parameters));
    if (name == "exposure" || name == "rate" || name == "gain") {
        const char *expected = "[min, max] with 0 < min <= max";
        const QJsonValue range = r.require("range", expected);
        const QJsonArray bounds = range.toArray();
        if (!range.isArray() || bounds.size() != 2 || !bounds[0].isDouble() || !bounds[1].isDouble()
            || !(bounds[0].toDouble() > 0.0) || !(bounds[1].toDouble() >= bounds[0].toDouble()))
            r.fail("range", expected, json::describeValue(range));
        cmd.min_value = bounds[0].toDouble();
        cmd.max_value = bounds[1].toDouble();
        cmd.initial = r.optionalNumber("initial", Range::between(cmd.min_value, cmd.max_value));
    } else {
        for (const char *k : {"range", "initial"})
            if (r.has(k))
                r.fail(k, "no " + std::string(k) + " on " + name, "one");
    }
    return cmd;
}

} // namespace

FrameDescription parseFrameDescription(const std::string &json, const std::string &source)
{
    JsonObjectReader top = json::parseJsonObject(json, source);
    top.refuseUnknown({"schema", "version", "name", "byte_order", "detector", "rate_hz", "framing", "check", "fields",
                       "stars", "attitude", "commands"});
    if (const std::string schema = top.string("schema"); schema != "starbench.telemetry")
        top.fail("schema", "\"starbench.telemetry\"", "\"" + schema + "\"");
    if (const int version = top.integer("version"); version != 1)
        top.fail("version", "1, the version this build reads", std::to_string(version));
    FrameDescription d;
    d.source = source;
    d.name = top.string("name", true);
    const ByteOrder order = description::byteOrder(top, ByteOrder::Big);
    d.nominal_rate_hz = top.optionalNumber("rate_hz", Range::between(0.0, 100000.0, "Hz")).value_or(0.0);
    readDetector(top.object("detector"), d.detector);
    readFraming(top.object("framing"), d.framing, order);
    if (std::optional<JsonObjectReader> check = top.optionalObject("check"))
        d.check = readCheck(*check, d.framing, order);

    // Fields end before the check value of the shortest frame.
    const std::size_t check_room =
        d.check ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(d.framing.min_length) + d.check->at_from_end)
                : d.framing.min_length;
    std::set<std::string> names;
    const json::JsonArrayReader fields = top.array("fields");
    if (fields.empty())
        top.fail("fields", "a non-empty array of fields", "an empty array");
    for (std::size_t i = 0; i < fields.size(); ++i) {
        JsonObjectReader entry = fields.object(i);
        Field f = description::field(entry, names, order);
        checkInside(entry, f.at, scalarSize(f.scalar.type) * (f.quaternion ? 4 : 1), d.framing.sync.size(), check_room,
                    "before the check of the shortest frame");
        d.fields.push_back(std::move(f));
    }
    if (std::optional<JsonObjectReader> stars = top.optionalObject("stars"))
        d.stars = readStars(*stars, d, order);
    readAttitude(top.object("attitude"), d, d.attitude);

    if (std::optional<JsonObjectReader> commands = top.optionalObject("commands")) {
        commands->refuseUnknown({"mode", "exposure", "reset", "rate", "gain"});
        for (const QString &name : commands->raw().keys())
            d.commands[name.toStdString()] = readCommand(commands->object(name.toStdString()), name.toStdString(), order);
    }
    return d;
}

FrameDescription loadFrameDescription(const std::string &path)
{
    return parseFrameDescription(files::readBoundedFile(path, "telemetry description"), path);
}

std::vector<std::string> shippedDescriptionNames()
{
    std::vector<std::string> names;
    for (const QFileInfo &f : QDir(QStringLiteral(":/telemetry")).entryInfoList({QStringLiteral("*.json")}, QDir::Files))
        names.push_back(f.completeBaseName().toStdString());
    return names;
}

FrameDescription loadNamedDescription(const std::string &name_or_path, const std::string &base_directory)
{
    const QString name = QString::fromStdString(name_or_path);
    if (!name.contains(QLatin1Char('/')) && !name.endsWith(QLatin1String(".json"))) {
        QFile file(QStringLiteral(":/telemetry/%1.json").arg(name));
        if (!file.open(QIODevice::ReadOnly)) {
            std::string known;
            for (const std::string &n : shippedDescriptionNames())
                known += (known.empty() ? "" : ", ") + n;
            throw std::invalid_argument("unknown telemetry description \"" + name_or_path + "\" (shipped: " + known +
                                        "; or the path of a JSON file)");
        }
        return parseFrameDescription(file.readAll().toStdString(), name_or_path);
    }
    QString path = name;
    if (!base_directory.empty() && QDir::isRelativePath(path))
        path = QDir(QString::fromStdString(base_directory)).filePath(path);
    return loadFrameDescription(path.toStdString());
}

} // namespace starbench::hal::telemetry
