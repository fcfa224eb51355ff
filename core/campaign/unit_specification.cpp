#include "core/campaign/unit_specification.h"

#include "core/campaign/campaign_checks.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace starbench {
namespace {

std::string normalisedModel(const std::string &model)
{
    const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
    auto first = std::find_if_not(model.begin(), model.end(), blank);
    auto last = std::find_if_not(model.rbegin(), model.rend(), blank).base();
    std::string out = first < last ? std::string(first, last) : std::string();
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::string describe(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return value.toBool() ? "true" : "false";
    case QJsonValue::Double: return QString::number(value.toDouble(), 'g', 10).toStdString();
    case QJsonValue::String: return "\"" + value.toString().left(40).toStdString() + "\"";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

} // namespace

UnitSpecification parseUnitSpecification(std::string_view json, const std::string &source)
{
    files::rejectDuplicateJsonKeys(json, source);
    const auto bad = [&source](const std::string &key, const std::string &expected, const QJsonValue &got) {
        return std::invalid_argument(source + ": " + key + ": expected " + expected + ", got " + describe(got));
    };
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(json.data(), static_cast<qsizetype>(json.size())), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw std::invalid_argument(source + ": (document): expected a JSON object, got " +
                                    (error.error != QJsonParseError::NoError ? error.errorString().toStdString()
                                                                             : std::string("another JSON value")));
    const QJsonObject root = doc.object();
    for (const QString &key : root.keys())
        if (key != QLatin1String("schema") && key != QLatin1String("version") && key != QLatin1String("model") &&
            key != QLatin1String("title") && key != QLatin1String("limits"))
            throw bad(key.toStdString(), "one of schema, version, model, title, limits", root.value(key));
    if (root.value("schema").toString() != QLatin1String("starbench.unit_specification"))
        throw bad("schema", "\"starbench.unit_specification\"", root.value("schema"));
    if (root.value("version").toDouble() != 1.0)
        throw bad("version", "1", root.value("version"));
    UnitSpecification spec;
    spec.source = source;
    const QJsonValue model = root.value("model");
    if (!model.isString() || normalisedModel(model.toString().toStdString()).empty())
        throw bad("model", "the unit model's name", model);
    spec.model = model.toString().trimmed().toStdString();
    const QJsonValue title = root.value("title");
    if (!title.isUndefined() && !title.isString())
        throw bad("title", "a text", title);
    spec.title = title.isString() ? title.toString().toStdString() : spec.model;
    const QJsonValue limits = root.value("limits");
    if (!limits.isObject() || limits.toObject().isEmpty())
        throw bad("limits", "an object of quantity: 3-sigma arcsec", limits);
    const QJsonObject object = limits.toObject();
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string quantity = it.key().toStdString();
        const std::string key = "limits." + quantity;
        if (const std::optional<std::string> refusal = limitRefusal(quantity))
            throw std::invalid_argument(source + ": " + key + ": " + *refusal);
        if (!it.value().isDouble() || !std::isfinite(it.value().toDouble()) || it.value().toDouble() <= 0.0)
            throw bad(key, "a positive number of arcsec", it.value());
        spec.limits[quantity] = it.value().toDouble();
    }
    return spec;
}

UnitSpecification readUnitSpecificationFile(const std::string &path)
{
    return parseUnitSpecification(files::readBoundedFile(path, "unit specification"), path);
}

std::optional<UnitSpecification> findUnitSpecification(const std::vector<UnitSpecification> &specifications,
                                                       const std::string &model)
{
    const std::string wanted = normalisedModel(model);
    if (wanted.empty())
        return std::nullopt;
    std::optional<UnitSpecification> found;
    for (const UnitSpecification &spec : specifications) {
        if (normalisedModel(spec.model) != wanted)
            continue;
        if (found)
            throw std::invalid_argument("two specifications for the model \"" + model + "\": " + found->source + " and " +
                                        spec.source);
        found = spec;
    }
    return found;
}

SpecificationLimits limitsWithSpecification(const std::optional<UnitSpecification> &specification,
                                            const SpecificationLimits &explicit_limits)
{
    SpecificationLimits limits = specification ? specification->limits : SpecificationLimits{};
    for (const auto &[quantity, limit] : explicit_limits)
        limits[quantity] = limit;
    return limits;
}

} // namespace starbench
