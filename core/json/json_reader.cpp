#include "core/json/json_reader.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace starbench::json {
namespace {

QLatin1String latin(std::string_view key)
{
    return QLatin1String(key.data(), qsizetype(key.size()));
}

std::string quoted(const QString &text)
{
    constexpr qsizetype kShown = 60;  // a long value is cut, not copied whole into a message
    const QString shown = text.size() > kShown ? text.left(kShown) + QStringLiteral("...") : text;
    return "\"" + shown.toStdString() + "\"";
}

} // namespace

Range Range::any(std::string unit)
{
    Range r;
    r.unit = std::move(unit);
    return r;
}

Range Range::above(double min, std::string unit)
{
    Range r = any(std::move(unit));
    r.min = min;
    r.min_open = true;
    return r;
}

Range Range::atLeast(double min, std::string unit)
{
    Range r = any(std::move(unit));
    r.min = min;
    return r;
}

Range Range::between(double min, double max, std::string unit)
{
    Range r = any(std::move(unit));
    r.min = min;
    r.max = max;
    return r;
}

bool Range::contains(double value) const
{
    if (!std::isfinite(value))
        return false;
    if (min_open ? value <= min : value < min)
        return false;
    return max_open ? value < max : value <= max;
}

std::string Range::describe() const
{
    const std::string in_unit = unit.empty() ? "" : " " + unit;
    const bool has_min = std::isfinite(min);
    const bool has_max = std::isfinite(max);
    if (has_min && has_max) {
        std::string text = "in " + formatNumber(min) + " .. " + formatNumber(max) + in_unit;
        if (min_open && max_open)
            text += " (" + formatNumber(min) + " and " + formatNumber(max) + " excluded)";
        else if (min_open || max_open)
            text += " (" + formatNumber(min_open ? min : max) + " excluded)";
        return text;
    }
    if (has_min)
        return (min_open ? "above " : "at least ") + formatNumber(min) + in_unit;
    if (has_max)
        return (max_open ? "below " : "at most ") + formatNumber(max) + in_unit;
    return unit.empty() ? "" : "in " + unit;
}

std::string describeValue(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return value.toBool() ? "true" : "false";
    case QJsonValue::Double: return "a number " + formatNumber(value.toDouble());
    case QJsonValue::String: return "a string " + quoted(value.toString());
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

JsonObjectReader::JsonObjectReader(QJsonObject object, std::string source, std::string path)
    : object_(std::move(object)), source_(std::move(source)), path_(std::move(path))
{
}

std::string JsonObjectReader::pathOf(std::string_view key) const
{
    return keyPath(path_, std::string(key));
}

bool JsonObjectReader::has(std::string_view key) const
{
    return object_.contains(latin(key));
}

void JsonObjectReader::fail(std::string_view key, const std::string &expected, const std::string &got) const
{
    throw JsonFieldError(source_, pathOf(key), expected, got);
}

void JsonObjectReader::failHere(const std::string &expected, const std::string &got) const
{
    throw JsonFieldError(source_, path_, expected, got);
}

QJsonValue JsonObjectReader::take(std::string_view key)
{
    read_.insert(QString::fromUtf8(key.data(), qsizetype(key.size())));
    return object_.value(latin(key));
}

QJsonValue JsonObjectReader::require(std::string_view key, const std::string &expected)
{
    const QJsonValue value = take(key);
    if (value.isUndefined())
        fail(key, expected, "nothing");
    return value;
}

const QJsonValue &JsonObjectReader::checked(std::string_view key, const QJsonValue &value, const Range &range,
                                            bool whole, const Range &shown) const
{
    const std::string limits = shown.describe();
    const std::string expected = std::string(whole ? "a whole number" : "a number") + (limits.empty() ? "" : " " + limits);
    if (!value.isDouble())
        fail(key, expected, describeValue(value));
    const double x = value.toDouble();
    if ((whole && x != std::floor(x)) || !range.contains(x))
        fail(key, expected, formatNumber(x));
    return value;
}

double JsonObjectReader::number(std::string_view key, const Range &range)
{
    const std::string limits = range.describe();
    const QJsonValue value = require(key, "a number" + (limits.empty() ? "" : " " + limits));
    return checked(key, value, range, false, range).toDouble();
}

std::optional<double> JsonObjectReader::optionalNumber(std::string_view key, const Range &range)
{
    const QJsonValue value = take(key);
    if (value.isUndefined())
        return std::nullopt;
    return checked(key, value, range, false, range).toDouble();
}

int JsonObjectReader::integer(std::string_view key, const Range &range)
{
    Range bounded = range;
    bounded.min = std::max(bounded.min, double(std::numeric_limits<int>::min()));
    bounded.max = std::min(bounded.max, double(std::numeric_limits<int>::max()));
    const std::string limits = range.describe();
    const QJsonValue value = require(key, "a whole number" + (limits.empty() ? "" : " " + limits));
    return static_cast<int>(checked(key, value, bounded, true, range).toDouble());
}

std::optional<int> JsonObjectReader::optionalInteger(std::string_view key, const Range &range)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return integer(key, range);
}

std::uint64_t JsonObjectReader::unsignedInteger(std::string_view key, bool digits_allowed)
{
    constexpr double kExactLimit = 9007199254740992.0;  // 2^53: every whole number below is exact
    const std::string expected = digits_allowed ? "a whole number in 0 .. 9007199254740992 or a string of digits"
                                                : "a whole number in 0 .. 9007199254740992";
    const QJsonValue value = require(key, expected);
    if (value.isDouble()) {
        const double x = value.toDouble();
        if (x < 0.0 || x != std::floor(x) || x > kExactLimit)
            fail(key, expected, formatNumber(x));
        return static_cast<std::uint64_t>(x);
    }
    bool ok = false;
    const qulonglong digits = digits_allowed && value.isString() ? value.toString().toULongLong(&ok, 10) : 0;
    if (!ok)
        fail(key, expected, describeValue(value));
    return static_cast<std::uint64_t>(digits);
}

std::optional<std::uint64_t> JsonObjectReader::optionalUnsignedInteger(std::string_view key, bool digits_allowed)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return unsignedInteger(key, digits_allowed);
}

bool JsonObjectReader::boolean(std::string_view key)
{
    const QJsonValue value = require(key, "true or false");
    if (!value.isBool())
        fail(key, "true or false", describeValue(value));
    return value.toBool();
}

std::optional<bool> JsonObjectReader::optionalBoolean(std::string_view key)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return boolean(key);
}

std::string JsonObjectReader::string(std::string_view key, bool non_empty)
{
    const std::string expected = non_empty ? "a non-empty string" : "a string";
    const QJsonValue value = require(key, expected);
    if (!value.isString() || (non_empty && value.toString().isEmpty()))
        fail(key, expected, describeValue(value));
    return value.toString().toStdString();
}

std::optional<std::string> JsonObjectReader::optionalString(std::string_view key, bool non_empty)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return string(key, non_empty);
}

JsonObjectReader JsonObjectReader::object(std::string_view key, const std::string &missing_hint)
{
    const std::string expected = missing_hint.empty() ? "an object" : "an object (" + missing_hint + ")";
    const QJsonValue value = require(key, expected);
    if (!value.isObject())
        fail(key, expected, describeValue(value));
    return {value.toObject(), source_, pathOf(key)};
}

std::optional<JsonObjectReader> JsonObjectReader::optionalObject(std::string_view key)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return object(key);
}

JsonArrayReader JsonObjectReader::array(std::string_view key)
{
    const QJsonValue value = require(key, "an array");
    if (!value.isArray())
        fail(key, "an array", describeValue(value));
    return {value.toArray(), source_, pathOf(key)};
}

std::optional<JsonArrayReader> JsonObjectReader::optionalArray(std::string_view key)
{
    if (!has(key)) {
        take(key);
        return std::nullopt;
    }
    return array(key);
}

void JsonObjectReader::refuseUnread(const std::string &known) const
{
    for (auto it = object_.begin(); it != object_.end(); ++it)
        if (!read_.count(it.key()))
            fail(it.key().toStdString(), known, "an unknown key");
}

void JsonObjectReader::refuseUnknown(std::initializer_list<std::string_view> known) const
{
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        bool is_known = false;
        std::string list;
        for (std::string_view k : known) {
            is_known = is_known || it.key() == latin(k);
            list += (list.empty() ? "" : ", ") + std::string(k);
        }
        if (!is_known)
            fail(it.key().toStdString(), "one of " + list, "an unknown key");
    }
}

JsonArrayReader::JsonArrayReader(QJsonArray array, std::string source, std::string path)
    : array_(std::move(array)), source_(std::move(source)), path_(std::move(path))
{
}

void JsonArrayReader::fail(std::size_t index, const std::string &expected, const std::string &got) const
{
    throw JsonFieldError(source_, pathOf(index), expected, got);
}

void JsonArrayReader::failHere(const std::string &expected, const std::string &got) const
{
    throw JsonFieldError(source_, path_, expected, got);
}

JsonObjectReader JsonArrayReader::object(std::size_t index) const
{
    const QJsonValue value = at(index);
    if (!value.isObject())
        fail(index, "an object", describeValue(value));
    return {value.toObject(), source_, pathOf(index)};
}

std::string JsonArrayReader::string(std::size_t index) const
{
    const QJsonValue value = at(index);
    if (!value.isString())
        fail(index, "a string", describeValue(value));
    return value.toString().toStdString();
}

JsonObjectReader parseJsonObject(std::string_view text, const std::string &source)
{
    QJsonParseError error{};
    const QJsonDocument document =
        QJsonDocument::fromJson(QByteArray::fromRawData(text.data(), qsizetype(text.size())), &error);
    if (error.error != QJsonParseError::NoError)
        throw JsonFieldError(source, "", "JSON",
                             "malformed JSON at offset " + std::to_string(error.offset) + " ("
                                 + error.errorString().toStdString() + ")");
    if (!document.isObject())
        throw JsonFieldError(source, "", "a JSON object at the top level",
                             document.isArray() ? "an array" : "a single value");
    refuseDuplicateKeys(text, source);
    return {document.object(), source, ""};
}

void refuseDuplicateKeys(std::string_view text, const std::string &source)
{
    if (const std::optional<files::DuplicateJsonKey> twice = files::findDuplicateJsonKey(text))
        throw JsonFieldError(source, keyPath(twice->object, twice->key), "each key once",
                             "a second \"" + twice->key + "\" (line " + std::to_string(twice->line) + ")");
}

JsonObjectReader readJsonObjectFile(const std::filesystem::path &path, std::string_view what,
                                    const std::string &source)
{
    std::string text;
    try {
        text = files::readBoundedFile(path, what);
    } catch (const files::FileReadError &e) {
        throw std::invalid_argument(e.what());
    }
    return parseJsonObject(text, source);
}

} // namespace starbench::json
