#include "core/campaign/unit_specification.h"

#include "core/campaign/campaign_checks.h"

#include "core/json/json_reader.h"
#include "hal/files/bounded_read.h"

#include <QJsonObject>
#include <algorithm>
#include <cctype>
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

} // namespace

UnitSpecification parseUnitSpecification(std::string_view json, const std::string &source)
{
    json::JsonObjectReader root = json::parseJsonObject(json, source);
    root.refuseUnknown({"schema", "version", "model", "title", "limits"});
    const QJsonValue schema = root.take("schema");
    if (schema.toString() != QLatin1String("starbench.unit_specification"))
        root.fail("schema", "\"starbench.unit_specification\"", json::describeValue(schema));
    const QJsonValue version = root.take("version");
    if (version.toDouble() != 1.0)
        root.fail("version", "1", json::describeValue(version));
    UnitSpecification spec;
    spec.source = source;
    const QJsonValue model = root.take("model");
    if (!model.isString() || normalisedModel(model.toString().toStdString()).empty())
        root.fail("model", "the unit model's name", json::describeValue(model));
    spec.model = model.toString().trimmed().toStdString();
    spec.title = root.optionalString("title").value_or(spec.model);
    const QJsonValue limits = root.take("limits");
    if (!limits.isObject() || limits.toObject().isEmpty())
        root.fail("limits", "an object of quantity: 3-sigma arcsec", limits.isObject() ? "an empty object"
                                                                                         : json::describeValue(limits));
    json::JsonObjectReader quantities(limits.toObject(), source, "limits");
    const QJsonObject &object = quantities.raw();
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string quantity = it.key().toStdString();
        if (const std::optional<std::string> refusal = limitRefusal(quantity)) {
            if (refusal->rfind("unknown quantity", 0) != 0)
                quantities.fail(quantity, "a quantity that takes a limit", "one that takes none: " + *refusal);
            std::string known;
            for (const std::string &k : knownQuantities())
                known += (known.empty() ? "" : ", ") + k;
            quantities.fail(quantity, "one of " + known, "an unknown quantity");
        }
        spec.limits[quantity] = quantities.number(quantity, json::Range::above(0, "arcsec"));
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
