#include "hal/telemetry/description_reader.h"

#include "hal/telemetry/checks.h"

#include "core/json/enum_names.h"

#include <QByteArray>
#include <QJsonArray>
#include <cmath>

namespace starbench::hal::telemetry::description {
namespace {

using json::Range;

inline constexpr json::EnumNames<ScalarType, 10> kScalarTypeNames{{{
    {ScalarType::U8, "u8"},   {ScalarType::U16, "u16"}, {ScalarType::U32, "u32"}, {ScalarType::U64, "u64"},
    {ScalarType::I8, "i8"},   {ScalarType::I16, "i16"}, {ScalarType::I32, "i32"}, {ScalarType::I64, "i64"},
    {ScalarType::F32, "f32"}, {ScalarType::F64, "f64"},
}}};

inline constexpr json::EnumNames<ByteOrder, 2> kByteOrderNames{{{
    {ByteOrder::Big, "big"},
    {ByteOrder::Little, "little"},
}}};

constexpr const char *kQuaternion = "quaternion";

// A number, or a string "0x1021" / "4129".
std::optional<std::uint32_t> word(JsonObjectReader &r, std::string_view key, bool required)
{
    const char *expected = "a 32-bit unsigned number or a string such as \"0x1021\"";
    const QJsonValue v = required ? r.require(key, expected) : r.take(key);
    if (v.isUndefined())
        return std::nullopt;
    if (v.isDouble() && v.toDouble() >= 0 && v.toDouble() <= 4294967295.0 && v.toDouble() == std::floor(v.toDouble()))
        return static_cast<std::uint32_t>(v.toDouble());
    if (v.isString()) {
        bool ok = false;
        const unsigned long long n = v.toString().toULongLong(&ok, 0);
        if (ok && n <= 0xFFFFFFFFull)
            return static_cast<std::uint32_t>(n);
    }
    r.fail(key, expected, json::describeValue(v));
}

void readBits(JsonObjectReader &r, ScalarType type, Scalar &s)
{
    const QJsonValue bits = r.take("bits");
    if (bits.isUndefined())
        return;
    const int width = static_cast<int>(scalarSize(type) * 8);
    const QJsonArray a = bits.toArray();
    if (scalarFloat(type))
        r.fail("bits", "no bit field on a floating-point type", json::describeValue(bits));
    if (!bits.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        r.fail("bits", "[lowest bit, bit count]", json::describeValue(bits));
    const int lsb = a[0].toInt(-1);
    const int count = a[1].toInt(-1);
    if (lsb < 0 || count < 1 || lsb + count > width)
        r.fail("bits", "bits inside the " + std::to_string(width) + "-bit value",
               "[" + std::to_string(lsb) + ", " + std::to_string(count) + "]");
    s.bit_lsb = lsb;
    s.bit_count = count;
}

void readEnumeration(JsonObjectReader &r, ScalarType type, Field &f)
{
    if (!r.has("enum"))
        return;
    JsonObjectReader names = r.object("enum");
    if (scalarFloat(type) || names.raw().isEmpty())
        r.fail("enum", "raw integer values with names, on an integer field", "an object");
    for (const QString &key : names.raw().keys()) {
        bool ok = false;
        const long long raw = key.toLongLong(&ok, 0);
        if (!ok)
            names.fail(key.toStdString(), "an integer key such as \"2\"", "\"" + key.toStdString() + "\"");
        f.enumeration[raw] = names.string(key.toStdString(), true);
    }
}

CheckSpec checkSpec(JsonObjectReader &r)
{
    const std::string algorithm = r.string("algorithm", true);
    if (auto preset = checkPreset(algorithm)) {
        for (const char *k : {"width", "poly", "init", "refin", "refout", "xorout", "complement"})
            if (r.has(k))
                r.fail(k, "no parameters on the preset \"" + algorithm + "\" (use \"crc\", \"sum\" or \"xor\")", "one");
        return *preset;
    }
    CheckSpec s;
    s.name = algorithm;
    if (algorithm == "crc") {
        s.kind = CheckSpec::Kind::Crc;
        s.width_bits = r.integer("width", Range::between(8, 32));
        s.poly = *word(r, "poly", true);
        s.init = word(r, "init", false).value_or(0);
        s.refin = r.optionalBoolean("refin").value_or(false);
        s.refout = r.optionalBoolean("refout").value_or(s.refin);
        s.xorout = word(r, "xorout", false).value_or(0);
        const std::uint32_t mask = s.width_bits >= 32 ? 0xFFFFFFFFu : (1u << s.width_bits) - 1u;
        for (auto [k, v] : {std::pair<const char *, std::uint32_t>{"poly", s.poly}, {"init", s.init}, {"xorout", s.xorout}})
            if ((v & ~mask) != 0)
                r.fail(k, "a value of " + std::to_string(s.width_bits) + " bits", std::to_string(v));
        if ((s.poly & 1u) == 0)
            r.fail("poly", "an odd polynomial (the x^0 term set)", std::to_string(s.poly));
    } else if (algorithm == "sum") {
        s.kind = CheckSpec::Kind::Sum;
        s.width_bits = r.optionalInteger("width", Range::between(8, 32)).value_or(8);
        if (s.width_bits != 8 && s.width_bits != 16 && s.width_bits != 32)
            r.fail("width", "8, 16 or 32", std::to_string(s.width_bits));
        const std::string complement = r.optionalString("complement", true).value_or("none");
        if (complement != "none" && complement != "twos")
            r.fail("complement", "\"none\" or \"twos\"", "\"" + complement + "\"");
        s.twos_complement = complement == "twos";
    } else if (algorithm == "xor") {
        s.kind = CheckSpec::Kind::Xor;
        s.width_bits = 8;
    } else {
        r.fail("algorithm", "one of " + checkPresetNames(), "\"" + algorithm + "\"");
    }
    return s;
}

} // namespace

std::vector<std::uint8_t> bytes(JsonObjectReader &r, std::string_view key)
{
    const char *expected = "hexadecimal bytes such as \"EB 90\"";
    const QJsonValue v = r.require(key, expected);
    QString s = v.toString();
    s.remove(QLatin1Char(' '));
    if (s.startsWith(QLatin1String("0x")) || s.startsWith(QLatin1String("0X")))
        s = s.mid(2);
    bool hex = v.isString() && !s.isEmpty() && s.size() % 2 == 0;
    for (QChar c : s)
        hex = hex && QStringLiteral("0123456789abcdefABCDEF").contains(c);
    if (!hex)
        r.fail(key, expected, json::describeValue(v));
    const QByteArray raw = QByteArray::fromHex(s.toLatin1());
    return std::vector<std::uint8_t>(raw.begin(), raw.end());
}

ByteOrder byteOrder(JsonObjectReader &r, ByteOrder fallback)
{
    return r.optionalChoice("byte_order", kByteOrderNames).value_or(fallback);
}

ScalarType scalarType(JsonObjectReader &r, std::string_view key)
{
    return r.choice(key, kScalarTypeNames);
}

Scalar scalar(JsonObjectReader &r, ScalarType type, ByteOrder default_order)
{
    Scalar s;
    s.type = type;
    s.byte_order = byteOrder(r, default_order);
    s.scale = r.optionalNumber("scale").value_or(1.0);
    if (s.scale == 0.0)
        r.fail("scale", "a non-zero number", "0");
    s.offset = r.optionalNumber("offset").value_or(0.0);
    readBits(r, type, s);
    return s;
}

Field field(JsonObjectReader r, std::set<std::string> &names, ByteOrder default_order)
{
    r.refuseUnknown({"name", "at", "type", "element", "byte_order", "scale", "offset", "bits", "enum", "order"});
    Field f;
    f.name = r.string("name", true);
    if (!names.insert(f.name).second)
        r.fail("name", "a name not used before", "\"" + f.name + "\" again");
    f.at = static_cast<std::size_t>(r.integer("at", Range::between(0, 65535)));
    const std::string type_name = r.string("type", true);
    f.quaternion = type_name == kQuaternion;
    ScalarType type = ScalarType::I32;
    if (f.quaternion) {
        type = scalarType(r, "element");
        const std::string order = r.optionalString("order", true).value_or("wxyz");
        if (order != "wxyz" && order != "xyzw")
            r.fail("order", "\"wxyz\" or \"xyzw\"", "\"" + order + "\"");
        f.scalar_first = order == "wxyz";
        if (r.has("bits") || r.has("enum"))
            r.fail(r.has("bits") ? "bits" : "enum", "no bit field or enumeration on a quaternion", "one");
    } else {
        const std::optional<ScalarType> named = kScalarTypeNames.find(type_name);
        if (!named)
            r.fail("type", kScalarTypeNames.expected() + ", " + kQuaternion, "\"" + type_name + "\"");
        type = *named;
        for (const char *k : {"element", "order"})
            if (r.has(k))
                r.fail(k, "it only on a quaternion", "it on a " + type_name);
    }
    f.scalar = scalar(r, type, default_order);
    readEnumeration(r, type, f);
    return f;
}

FrameCheck frameCheck(JsonObjectReader r, bool in_command, ByteOrder default_order)
{
    if (in_command)
        r.refuseUnknown({"algorithm", "width", "poly", "init", "refin", "refout", "xorout", "complement", "from",
                         "byte_order"});
    else
        r.refuseUnknown({"algorithm", "width", "poly", "init", "refin", "refout", "xorout", "complement", "from", "to",
                         "at", "byte_order"});
    FrameCheck c;
    c.spec = checkSpec(r);
    c.from = static_cast<std::size_t>(r.optionalInteger("from", Range::between(0, 65535)).value_or(0));
    const int size = static_cast<int>(c.spec.size_bytes());
    c.at_from_end = r.optionalInteger("at", Range::between(-65535, -size)).value_or(-size);
    c.to_from_end = r.optionalInteger("to", Range::between(-65535, 0)).value_or(static_cast<int>(c.at_from_end));
    c.byte_order = byteOrder(r, default_order);
    return c;
}

} // namespace starbench::hal::telemetry::description
