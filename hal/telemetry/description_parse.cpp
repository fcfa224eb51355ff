// The frame-description JSON reader: every key is checked where it is read, so each error
// names its dotted path ("FILE: fields[2].type: expected one of u8, ..., got \"u24\"");
// the layout (fields inside the frame, clear of the sync word and the check) is checked
// once the description is whole.
#include "hal/telemetry/frame_description.h"
#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <cmath>
#include <initializer_list>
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

std::string join(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string &path, int i) { return path + "[" + std::to_string(i) + "]"; }

std::string describe(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: {
        const double d = v.toDouble();
        if (d == std::floor(d) && std::fabs(d) < 1e15)
            return std::to_string(static_cast<long long>(d));
        return std::to_string(d);
    }
    case QJsonValue::String: return "\"" + v.toString().toStdString() + "\"";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: return "nothing";
    }
    return "?";
}

class Parser {
public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string &path, const std::string &expected, const std::string &got) const
    {
        throw std::invalid_argument(source_ + ": " + path + ": expected " + expected + ", got " + got);
    }

    QJsonObject object(const QJsonValue &v, const std::string &path) const
    {
        if (!v.isObject())
            fail(path, "an object", describe(v));
        return v.toObject();
    }

    void onlyKeys(const QJsonObject &o, const std::string &path, std::initializer_list<const char *> allowed) const
    {
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool known = false;
            std::string list;
            for (const char *a : allowed) {
                known = known || it.key() == QLatin1String(a);
                list += (list.empty() ? "" : ", ") + std::string(a);
            }
            if (!known)
                fail(join(path, it.key().toStdString()), "no such key (known: " + list + ")", "one");
        }
    }

    QJsonValue need(const QJsonObject &o, const char *key, const std::string &path) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            fail(join(path, key), "a value", "nothing");
        return v;
    }

    std::string text(const QJsonObject &o, const char *key, const std::string &path, bool required) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() && !required)
            return {};
        if (!v.isString() || v.toString().isEmpty())
            fail(join(path, key), "a non-empty string", describe(v));
        return v.toString().toStdString();
    }

    double number(const QJsonObject &o, const char *key, const std::string &path, double fallback, bool required = false,
                  double lo = -1e300, double hi = 1e300) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() && !required)
            return fallback;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(join(path, key), "a number", describe(v));
        const double d = v.toDouble();
        if (d < lo || d > hi)
            fail(join(path, key), "a number in " + std::to_string(lo) + " .. " + std::to_string(hi), describe(v));
        return d;
    }

    long long whole(const QJsonObject &o, const char *key, const std::string &path, long long fallback, bool required,
                    long long lo, long long hi) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() && !required)
            return fallback;
        const double d = v.toDouble(std::nan(""));
        if (!v.isDouble() || d != std::floor(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi))
            fail(join(path, key), "a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi), describe(v));
        return static_cast<long long>(d);
    }

    bool flag(const QJsonObject &o, const char *key, const std::string &path, bool fallback) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isBool())
            fail(join(path, key), "true or false", describe(v));
        return v.toBool();
    }

    // A number, or a string "0x1021" / "4129".
    std::uint32_t word(const QJsonObject &o, const char *key, const std::string &path, std::uint32_t fallback,
                       bool required) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() && !required)
            return fallback;
        if (v.isDouble() && v.toDouble() >= 0 && v.toDouble() <= 4294967295.0 && v.toDouble() == std::floor(v.toDouble()))
            return static_cast<std::uint32_t>(v.toDouble());
        if (v.isString()) {
            bool ok = false;
            const unsigned long long n = v.toString().toULongLong(&ok, 0);
            if (ok && n <= 0xFFFFFFFFull)
                return static_cast<std::uint32_t>(n);
        }
        fail(join(path, key), "a 32-bit unsigned number or a string such as \"0x1021\"", describe(v));
    }

    // "EB 90", "eb90", "0xEB90": hexadecimal bytes.
    std::vector<std::uint8_t> bytes(const QJsonValue &v, const std::string &path) const
    {
        QString s = v.toString();
        s.remove(QLatin1Char(' '));
        if (s.startsWith(QLatin1String("0x")) || s.startsWith(QLatin1String("0X")))
            s = s.mid(2);
        const QByteArray raw = QByteArray::fromHex(s.toLatin1());
        bool hex = v.isString() && !s.isEmpty() && s.size() % 2 == 0;
        for (QChar c : s)
            hex = hex && c.isLetterOrNumber() && QStringLiteral("0123456789abcdefABCDEF").contains(c);
        if (!hex)
            fail(path, "hexadecimal bytes such as \"EB 90\"", describe(v));
        return std::vector<std::uint8_t>(raw.begin(), raw.end());
    }

    ByteOrder byteOrder(const QJsonObject &o, const std::string &path, ByteOrder fallback) const
    {
        const QJsonValue v = o.value(QLatin1String("byte_order"));
        if (v.isUndefined())
            return fallback;
        if (v == QJsonValue(QStringLiteral("big")))
            return ByteOrder::Big;
        if (v == QJsonValue(QStringLiteral("little")))
            return ByteOrder::Little;
        fail(join(path, "byte_order"), "\"big\" or \"little\"", describe(v));
    }

    ScalarType scalarType(const QJsonValue &v, const std::string &path, bool allow_quaternion, bool *quaternion) const
    {
        static const std::pair<const char *, ScalarType> kTypes[] = {
            {"u8", ScalarType::U8},   {"u16", ScalarType::U16}, {"u32", ScalarType::U32}, {"u64", ScalarType::U64},
            {"i8", ScalarType::I8},   {"i16", ScalarType::I16}, {"i32", ScalarType::I32}, {"i64", ScalarType::I64},
            {"f32", ScalarType::F32}, {"f64", ScalarType::F64}};
        if (quaternion)
            *quaternion = false;
        for (const auto &[name, type] : kTypes)
            if (v == QJsonValue(QLatin1String(name)))
                return type;
        if (allow_quaternion && v == QJsonValue(QStringLiteral("quaternion"))) {
            *quaternion = true;
            return ScalarType::I32;
        }
        fail(path, std::string("one of u8, u16, u32, u64, i8, i16, i32, i64, f32, f64") +
                       (allow_quaternion ? ", quaternion" : ""),
             describe(v));
    }

    // type, byte_order, scale, offset, bits: the parts of a Scalar.
    Scalar scalar(const QJsonObject &o, const std::string &path, ScalarType type) const
    {
        Scalar s;
        s.type = type;
        s.byte_order = byteOrder(o, path, default_order_);
        s.scale = number(o, "scale", path, 1.0);
        if (s.scale == 0.0)
            fail(join(path, "scale"), "a non-zero number", "0");
        s.offset = number(o, "offset", path, 0.0);
        const QJsonValue bits = o.value(QLatin1String("bits"));
        if (!bits.isUndefined()) {
            const int width = static_cast<int>(scalarSize(type) * 8);
            const QJsonArray a = bits.toArray();
            if (scalarFloat(type))
                fail(join(path, "bits"), "no bit field on a floating-point type", describe(bits));
            if (!bits.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
                fail(join(path, "bits"), "[lowest bit, bit count]", describe(bits));
            const int lsb = a[0].toInt(-1);
            const int count = a[1].toInt(-1);
            if (lsb < 0 || count < 1 || lsb + count > width)
                fail(join(path, "bits"), "bits inside the " + std::to_string(width) + "-bit value",
                     "[" + std::to_string(lsb) + ", " + std::to_string(count) + "]");
            s.bit_lsb = lsb;
            s.bit_count = count;
        }
        return s;
    }

    Field field(const QJsonValue &v, const std::string &path, std::set<std::string> &names) const
    {
        const QJsonObject o = object(v, path);
        onlyKeys(o, path, {"name", "at", "type", "element", "byte_order", "scale", "offset", "bits", "enum", "order"});
        Field f;
        f.name = text(o, "name", path, true);
        if (!names.insert(f.name).second)
            fail(join(path, "name"), "a name not used before", "\"" + f.name + "\" again");
        f.at = static_cast<std::size_t>(whole(o, "at", path, 0, true, 0, 65535));
        ScalarType type = scalarType(need(o, "type", path), join(path, "type"), true, &f.quaternion);
        if (f.quaternion) {
            type = scalarType(need(o, "element", path), join(path, "element"), false, nullptr);
            const std::string order = o.contains(QLatin1String("order")) ? text(o, "order", path, true) : "wxyz";
            if (order != "wxyz" && order != "xyzw")
                fail(join(path, "order"), "\"wxyz\" or \"xyzw\"", "\"" + order + "\"");
            f.scalar_first = order == "wxyz";
            if (o.contains(QLatin1String("bits")) || o.contains(QLatin1String("enum")))
                fail(join(path, o.contains(QLatin1String("bits")) ? "bits" : "enum"), "no bit field or enumeration on a quaternion",
                     "one");
        } else {
            for (const char *k : {"element", "order"})
                if (o.contains(QLatin1String(k)))
                    fail(join(path, k), "it only on a quaternion", "it on a " + o.value(QLatin1String("type")).toString().toStdString());
        }
        f.scalar = scalar(o, path, type);
        const QJsonValue e = o.value(QLatin1String("enum"));
        if (!e.isUndefined()) {
            const QJsonObject eo = object(e, join(path, "enum"));
            if (scalarFloat(type) || eo.isEmpty())
                fail(join(path, "enum"), "raw integer values with names, on an integer field", describe(e));
            for (auto it = eo.begin(); it != eo.end(); ++it) {
                bool ok = false;
                const long long raw = it.key().toLongLong(&ok, 0);
                const std::string where = join(join(path, "enum"), it.key().toStdString());
                if (!ok)
                    fail(where, "an integer key such as \"2\"", "\"" + it.key().toStdString() + "\"");
                if (!it.value().isString() || it.value().toString().isEmpty())
                    fail(where, "a name", describe(it.value()));
                f.enumeration[raw] = it.value().toString().toStdString();
            }
        }
        return f;
    }

    CheckSpec checkSpec(const QJsonObject &o, const std::string &path) const
    {
        const std::string algorithm = text(o, "algorithm", path, true);
        if (auto preset = checkPreset(algorithm)) {
            for (const char *k : {"width", "poly", "init", "refin", "refout", "xorout", "complement"})
                if (o.contains(QLatin1String(k)))
                    fail(join(path, k), "no parameters on the preset \"" + algorithm + "\" (use \"crc\", \"sum\" or \"xor\")",
                         "one");
            return *preset;
        }
        CheckSpec s;
        s.name = algorithm;
        if (algorithm == "crc") {
            s.kind = CheckSpec::Kind::Crc;
            s.width_bits = static_cast<int>(whole(o, "width", path, 16, true, 8, 32));
            s.poly = word(o, "poly", path, 0, true);
            s.init = word(o, "init", path, 0, false);
            s.refin = flag(o, "refin", path, false);
            s.refout = flag(o, "refout", path, s.refin);
            s.xorout = word(o, "xorout", path, 0, false);
            const std::uint32_t mask = s.width_bits >= 32 ? 0xFFFFFFFFu : (1u << s.width_bits) - 1u;
            for (auto [k, v] : {std::pair<const char *, std::uint32_t>{"poly", s.poly}, {"init", s.init}, {"xorout", s.xorout}})
                if ((v & ~mask) != 0)
                    fail(join(path, k), "a value of " + std::to_string(s.width_bits) + " bits", std::to_string(v));
            if ((s.poly & 1u) == 0)
                fail(join(path, "poly"), "an odd polynomial (the x^0 term set)", std::to_string(s.poly));
        } else if (algorithm == "sum") {
            s.kind = CheckSpec::Kind::Sum;
            s.width_bits = static_cast<int>(whole(o, "width", path, 8, false, 8, 32));
            if (s.width_bits != 8 && s.width_bits != 16 && s.width_bits != 32)
                fail(join(path, "width"), "8, 16 or 32", std::to_string(s.width_bits));
            const std::string complement = o.contains(QLatin1String("complement")) ? text(o, "complement", path, true) : "none";
            if (complement != "none" && complement != "twos")
                fail(join(path, "complement"), "\"none\" or \"twos\"", "\"" + complement + "\"");
            s.twos_complement = complement == "twos";
        } else if (algorithm == "xor") {
            s.kind = CheckSpec::Kind::Xor;
            s.width_bits = 8;
        } else {
            fail(join(path, "algorithm"), "one of " + checkPresetNames(), "\"" + algorithm + "\"");
        }
        return s;
    }

    FrameCheck frameCheck(const QJsonValue &v, const std::string &path, bool in_command) const
    {
        const QJsonObject o = object(v, path);
        if (in_command)
            onlyKeys(o, path, {"algorithm", "width", "poly", "init", "refin", "refout", "xorout", "complement", "from", "byte_order"});
        else
            onlyKeys(o, path, {"algorithm", "width", "poly", "init", "refin", "refout", "xorout", "complement", "from", "to", "at",
                               "byte_order"});
        FrameCheck c;
        c.spec = checkSpec(o, path);
        c.from = static_cast<std::size_t>(whole(o, "from", path, 0, false, 0, 65535));
        const auto size = static_cast<long long>(c.spec.size_bytes());
        c.at_from_end = static_cast<std::ptrdiff_t>(whole(o, "at", path, -size, false, -65535, -size));
        c.to_from_end = static_cast<std::ptrdiff_t>(whole(o, "to", path, c.at_from_end, false, -65535, 0));
        c.byte_order = byteOrder(o, path, default_order_);
        return c;
    }

    std::string source_;
    ByteOrder default_order_ = ByteOrder::Big;
};

void checkInside(const Parser &p, const std::string &path, std::size_t at, std::size_t size, std::size_t sync,
                 std::size_t room, const std::string &room_what)
{
    if (at < sync)
        p.fail(join(path, "at"), "a place after the " + std::to_string(sync) + "-byte sync word", std::to_string(at));
    if (at + size > room)
        p.fail(join(path, "at"), "the field's " + std::to_string(size) + " bytes within the " + std::to_string(room) +
                                     " bytes " + room_what,
               std::to_string(at));
}

} // namespace

FrameDescription parseFrameDescription(const std::string &json, const std::string &source)
{
    Parser p(source);
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument(source + ": not JSON: " + error.errorString().toStdString() + " at offset " +
                                    std::to_string(error.offset));
    files::rejectDuplicateJsonKeys(json, source);
    const QJsonObject top = p.object(doc.object(), "(top level)");
    p.onlyKeys(top, "", {"schema", "version", "name", "byte_order", "detector", "rate_hz", "framing", "check", "fields",
                         "stars", "attitude", "commands"});
    if (top.value(QLatin1String("schema")) != QJsonValue(QStringLiteral("starbench.telemetry")))
        p.fail("schema", "\"starbench.telemetry\"", describe(top.value(QLatin1String("schema"))));
    p.whole(top, "version", "", 1, true, 1, 1);
    FrameDescription d;
    d.source = source;
    d.name = p.text(top, "name", "", true);
    p.default_order_ = p.byteOrder(top, "", ByteOrder::Big);
    d.nominal_rate_hz = p.number(top, "rate_hz", "", 0.0, false, 0.0, 100000.0);

    const QJsonObject det = p.object(p.need(top, "detector", ""), "detector");
    p.onlyKeys(det, "detector", {"width_px", "height_px", "field_of_view_deg"});
    d.detector.width_px = static_cast<int>(p.whole(det, "width_px", "detector", 0, true, 1, 65535));
    d.detector.height_px = static_cast<int>(p.whole(det, "height_px", "detector", 0, true, 1, 65535));
    d.detector.field_of_view_deg = p.number(det, "field_of_view_deg", "detector", 0, true, 1e-3, 179.0);

    // Framing.
    const QJsonObject fr = p.object(p.need(top, "framing", ""), "framing");
    p.onlyKeys(fr, "framing", {"sync", "length", "escape"});
    Framing &framing = d.framing;
    framing.sync = p.bytes(p.need(fr, "sync", "framing"), "framing.sync");
    if (framing.sync.size() > 8)
        p.fail("framing.sync", "1 to 8 bytes", std::to_string(framing.sync.size()) + " bytes");
    const QJsonValue length = p.need(fr, "length", "framing");
    if (length.isDouble()) {
        framing.fixed_length = static_cast<std::size_t>(p.whole(fr, "length", "framing", 0, true, 1, 65535));
        if (framing.fixed_length <= framing.sync.size())
            p.fail("framing.length", "more than the sync word's " + std::to_string(framing.sync.size()) + " bytes",
                   std::to_string(framing.fixed_length));
        framing.min_length = framing.max_length = framing.fixed_length;
    } else {
        const std::string lp = "framing.length";
        const QJsonObject lo = p.object(length, lp);
        p.onlyKeys(lo, lp, {"at", "type", "byte_order", "bits", "adds", "min", "max"});
        framing.length_at = static_cast<std::size_t>(p.whole(lo, "at", lp, 0, true, 0, 65535));
        const ScalarType t = p.scalarType(p.need(lo, "type", lp), lp + ".type", false, nullptr);
        if (scalarFloat(t) || scalarSize(t) > 4)
            p.fail(lp + ".type", "an integer of 8 to 32 bits", describe(lo.value(QLatin1String("type"))));
        framing.length_scalar = p.scalar(lo, lp, t);
        framing.length_adds = p.whole(lo, "adds", lp, 0, false, -65535, 65535);
        framing.max_length = static_cast<std::size_t>(p.whole(lo, "max", lp, 0, true, 1, 65535));
        framing.min_length = static_cast<std::size_t>(
            p.whole(lo, "min", lp, static_cast<long long>(framing.length_at + scalarSize(t)), false, 1,
                    static_cast<long long>(framing.max_length)));
        if (framing.length_at < framing.sync.size() || framing.length_at + scalarSize(t) > framing.min_length)
            p.fail(lp + ".at", "the length field after the sync word and within the shortest frame (" +
                                   std::to_string(framing.min_length) + " bytes)",
                   std::to_string(framing.length_at));
    }
    if (const QJsonValue esc = fr.value(QLatin1String("escape")); !esc.isUndefined()) {
        const QJsonObject eo = p.object(esc, "framing.escape");
        p.onlyKeys(eo, "framing.escape", {"marker", "xor"});
        const auto marker = p.bytes(p.need(eo, "marker", "framing.escape"), "framing.escape.marker");
        const auto x = p.bytes(p.need(eo, "xor", "framing.escape"), "framing.escape.xor");
        if (marker.size() != 1)
            p.fail("framing.escape.marker", "one byte", std::to_string(marker.size()) + " bytes");
        if (x.size() != 1 || x[0] == 0)
            p.fail("framing.escape.xor", "one non-zero byte", std::to_string(x.size()) + " bytes");
        framing.escape_marker = marker[0];
        framing.escape_xor = x[0];
    }

    // The check.
    if (const QJsonValue check = top.value(QLatin1String("check")); !check.isUndefined()) {
        d.check = p.frameCheck(check, "check", false);
        if (d.check->to_from_end > d.check->at_from_end)
            p.fail("check.to", "a covered range that ends at or before the check value (at " +
                                   std::to_string(d.check->at_from_end) + ")",
                   std::to_string(d.check->to_from_end));
        if (static_cast<std::ptrdiff_t>(framing.min_length) + d.check->at_from_end < static_cast<std::ptrdiff_t>(framing.sync.size()) ||
            static_cast<std::ptrdiff_t>(framing.min_length) + d.check->to_from_end <= static_cast<std::ptrdiff_t>(d.check->from))
            p.fail("check.from", "a covered range inside the shortest frame (" + std::to_string(framing.min_length) + " bytes)",
                   std::to_string(d.check->from));
    }
    // Fields end before the check value of the shortest frame.
    const std::size_t check_room =
        d.check ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(framing.min_length) + d.check->at_from_end)
                : framing.min_length;

    std::set<std::string> names;
    const QJsonValue fields = p.need(top, "fields", "");
    if (!fields.isArray() || fields.toArray().isEmpty())
        p.fail("fields", "a non-empty array of fields", describe(fields));
    const QJsonArray fa = fields.toArray();
    for (int i = 0; i < fa.size(); ++i) {
        Field f = p.field(fa[i], index("fields", i), names);
        checkInside(p, index("fields", i), f.at, scalarSize(f.scalar.type) * (f.quaternion ? 4 : 1), framing.sync.size(),
                    check_room, "before the check of the shortest frame");
        d.fields.push_back(std::move(f));
    }

    auto needField = [&](const std::string &name, const std::string &path, bool quaternion) -> const Field & {
        const Field *f = d.field(name);
        if (!f)
            p.fail(path, "the name of a field", "\"" + name + "\"");
        if (f->quaternion != quaternion)
            p.fail(path, quaternion ? "a quaternion field" : "a number field", "\"" + name + "\"");
        return *f;
    };

    if (const QJsonValue stars = top.value(QLatin1String("stars")); !stars.isUndefined()) {
        const QJsonObject so = p.object(stars, "stars");
        p.onlyKeys(so, "stars", {"count", "at", "stride", "max", "fields"});
        StarBlock b;
        b.count_field = p.text(so, "count", "stars", true);
        const Field &count = needField(b.count_field, "stars.count", false);
        if (scalarFloat(count.scalar.type))
            p.fail("stars.count", "an integer field", "\"" + b.count_field + "\"");
        b.at = static_cast<std::size_t>(p.whole(so, "at", "stars", 0, true, 0, 65535));
        b.stride = static_cast<std::size_t>(p.whole(so, "stride", "stars", 0, true, 1, 4096));
        b.max_stars = static_cast<std::size_t>(p.whole(so, "max", "stars", 0, true, 1, 1024));
        const QJsonValue sf = p.need(so, "fields", "stars");
        if (!sf.isArray() || sf.toArray().isEmpty())
            p.fail("stars.fields", "a non-empty array of fields", describe(sf));
        std::set<std::string> star_names;
        const QJsonArray sfa = sf.toArray();
        for (int i = 0; i < sfa.size(); ++i) {
            const std::string path = index("stars.fields", i);
            Field f = p.field(sfa[i], path, star_names);
            if (f.quaternion)
                p.fail(join(path, "type"), "a number type", "\"quaternion\"");
            checkInside(p, path, f.at, scalarSize(f.scalar.type), 0, b.stride, "of one star entry (stride)");
            b.fields.push_back(std::move(f));
        }
        for (const char *required : {"x_px", "y_px"})
            if (!star_names.count(required))
                p.fail("stars.fields", std::string("a field named ") + required, "none");
        const std::size_t end = b.at + b.stride * b.max_stars;
        const std::size_t room = d.check ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(framing.max_length) +
                                                                     d.check->at_from_end)
                                         : framing.max_length;
        if (b.at < framing.sync.size() || end > room)
            p.fail("stars.at", "a block of max * stride = " + std::to_string(b.stride * b.max_stars) +
                                   " bytes after the sync word and before the check of the longest frame (" +
                                   std::to_string(room) + " bytes)",
                   std::to_string(b.at));
        d.stars = std::move(b);
    }

    const QJsonObject at = p.object(p.need(top, "attitude", ""), "attitude");
    p.onlyKeys(at, "attitude", {"quaternion", "star_count", "valid", "time"});
    AttitudeMapping &a = d.attitude;
    a.quaternion = p.text(at, "quaternion", "attitude", true);
    needField(a.quaternion, "attitude.quaternion", true);
    a.star_count = p.text(at, "star_count", "attitude", false);
    if (!a.star_count.empty())
        needField(a.star_count, "attitude.star_count", false);
    if (const QJsonValue valid = at.value(QLatin1String("valid")); !valid.isUndefined()) {
        const QJsonObject vo = p.object(valid, "attitude.valid");
        p.onlyKeys(vo, "attitude.valid", {"field", "in"});
        a.valid_field = p.text(vo, "field", "attitude.valid", true);
        needField(a.valid_field, "attitude.valid.field", false);
        const QJsonValue in = p.need(vo, "in", "attitude.valid");
        if (!in.isArray() || in.toArray().isEmpty())
            p.fail("attitude.valid.in", "a non-empty array of values (names or numbers)", describe(in));
        for (const QJsonValue &v : in.toArray()) {
            if (v.isString())
                a.valid_values.push_back(v.toString().toStdString());
            else if (v.isDouble() && v.toDouble() == std::floor(v.toDouble()))
                a.valid_values.push_back(std::to_string(static_cast<long long>(v.toDouble())));
            else
                p.fail("attitude.valid.in", "names or whole numbers", describe(v));
        }
    }
    if (const QJsonValue time = at.value(QLatin1String("time")); !time.isUndefined()) {
        const std::string tp = "attitude.time";
        const QJsonObject to = p.object(time, tp);
        p.onlyKeys(to, tp, {"counter", "rate_hz", "seconds", "subseconds", "per_second", "latency_s", "latency_exposures"});
        a.latency_s = p.number(to, "latency_s", tp, 0.0, false, 0.0, 60.0);
        a.latency_exposures = p.number(to, "latency_exposures", tp, 0.0, false, 0.0, 10.0);
        if (to.contains(QLatin1String("counter"))) {
            a.counter = p.text(to, "counter", tp, true);
            const Field &c = needField(a.counter, tp + ".counter", false);
            if (scalarFloat(c.scalar.type) || scalarSigned(c.scalar.type))
                p.fail(tp + ".counter", "an unsigned integer field", "\"" + a.counter + "\"");
            a.counter_rate_hz = p.number(to, "rate_hz", tp, 0, true, 1e-6, 1e12);
            for (const char *k : {"seconds", "subseconds", "per_second"})
                if (to.contains(QLatin1String(k)))
                    p.fail(join(tp, k), "a counter or seconds and subseconds, not both", "both");
        } else {
            a.seconds = p.text(to, "seconds", tp, true);
            needField(a.seconds, tp + ".seconds", false);
            a.subseconds = p.text(to, "subseconds", tp, false);
            if (!a.subseconds.empty()) {
                needField(a.subseconds, tp + ".subseconds", false);
                a.subseconds_per_second = p.number(to, "per_second", tp, 0, true, 1.0, 1e18);
            }
            if (to.contains(QLatin1String("rate_hz")))
                p.fail(tp + ".rate_hz", "a rate only with a counter", "one");
        }
    }

    if (const QJsonValue commands = top.value(QLatin1String("commands")); !commands.isUndefined()) {
        const QJsonObject co = p.object(commands, "commands");
        for (auto it = co.begin(); it != co.end(); ++it) {
            const std::string name = it.key().toStdString();
            const std::string cp = join("commands", name);
            static const std::set<std::string> kCommands = {"mode", "exposure", "reset", "rate", "gain"};
            if (!kCommands.count(name))
                p.fail(cp, "one of mode, exposure, reset, rate, gain", "\"" + name + "\"");
            const QJsonObject c = p.object(it.value(), cp);
            p.onlyKeys(c, cp, {"frame", "range", "initial"});
            Command cmd;
            cmd.name = name;
            const QJsonValue frame = p.need(c, "frame", cp);
            if (!frame.isArray() || frame.toArray().isEmpty())
                p.fail(join(cp, "frame"), "a non-empty array of parts", describe(frame));
            const QJsonArray parts = frame.toArray();
            std::size_t command_length = 0;
            int parameters = 0;
            for (int i = 0; i < parts.size(); ++i) {
                const std::string pp = index(join(cp, "frame"), i);
                const QJsonObject po = p.object(parts[i], pp);
                CommandPart part;
                const int kinds = int(po.contains(QLatin1String("bytes"))) + int(po.contains(QLatin1String("value"))) +
                                  int(po.contains(QLatin1String("check")));
                if (kinds != 1)
                    p.fail(pp, "exactly one of \"bytes\", \"value\", \"check\"", std::to_string(kinds));
                if (po.contains(QLatin1String("bytes"))) {
                    p.onlyKeys(po, pp, {"bytes"});
                    part.bytes = p.bytes(po.value(QLatin1String("bytes")), join(pp, "bytes"));
                    command_length += part.bytes.size();
                } else if (po.contains(QLatin1String("value"))) {
                    p.onlyKeys(po, pp, {"value", "byte_order", "scale", "offset", "names"});
                    part.kind = CommandPart::Kind::Parameter;
                    part.scalar = p.scalar(po, pp, p.scalarType(po.value(QLatin1String("value")), join(pp, "value"), false, nullptr));
                    if (const QJsonValue named = po.value(QLatin1String("names")); !named.isUndefined()) {
                        const QJsonObject no = p.object(named, join(pp, "names"));
                        for (auto n = no.begin(); n != no.end(); ++n) {
                            const double v = n.value().toDouble(std::nan(""));
                            if (!n.value().isDouble() || v != std::floor(v))
                                p.fail(join(join(pp, "names"), n.key().toStdString()), "a whole number", describe(n.value()));
                            part.names[n.key().toStdString()] = static_cast<std::int64_t>(v);
                        }
                    }
                    command_length += scalarSize(part.scalar.type);
                    ++parameters;
                } else {
                    part.kind = CommandPart::Kind::Check;
                    part.check = p.frameCheck(po.value(QLatin1String("check")), join(pp, "check"), true);
                    if (part.check.from >= command_length)
                        p.fail(join(join(pp, "check"), "from"), "a start before this part (" + std::to_string(command_length) + ")",
                               std::to_string(part.check.from));
                    command_length += part.check.spec.size_bytes();
                }
                cmd.parts.push_back(std::move(part));
            }
            if (parameters > 1)
                p.fail(join(cp, "frame"), "at most one value", std::to_string(parameters));
            const bool needs_parameter = name != "reset";
            if (needs_parameter != (parameters == 1))
                p.fail(join(cp, "frame"), needs_parameter ? "one value part" : "no value part (reset takes none)",
                       std::to_string(parameters));
            if (name == "exposure" || name == "rate" || name == "gain") {
                const QJsonValue range = p.need(c, "range", cp);
                const QJsonArray r = range.toArray();
                if (!range.isArray() || r.size() != 2 || !r[0].isDouble() || !r[1].isDouble() ||
                    !(r[0].toDouble() > 0.0) || !(r[1].toDouble() >= r[0].toDouble()))
                    p.fail(join(cp, "range"), "[min, max] with 0 < min <= max", describe(range));
                cmd.min_value = r[0].toDouble();
                cmd.max_value = r[1].toDouble();
                if (c.contains(QLatin1String("initial")))
                    cmd.initial = p.number(c, "initial", cp, 0.0, true, cmd.min_value, cmd.max_value);
            } else {
                for (const char *k : {"range", "initial"})
                    if (c.contains(QLatin1String(k)))
                        p.fail(join(cp, k), "no " + std::string(k) + " on " + name, "one");
            }
            d.commands[name] = std::move(cmd);
        }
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
