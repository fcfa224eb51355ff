#include "core/campaign/star_layout.h"

#include "core/campaign/star_catalogue.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace starbench {
namespace {

// The "catalogue" object: a sensor's catalogue file (relative to the layout file) and the
// field it is looked at in (CatalogueField).
template <typename Bad>
std::vector<Eigen::Vector3d> catalogueDirections(const QJsonValue &value, const std::string &layout_path, const Bad &bad)
{
    if (!value.isObject())
        throw bad("catalogue", "expected an object with file, boresight_ra_deg, boresight_dec_deg, field_of_view_deg");
    const QJsonObject object = value.toObject();
    static const char *const known[] = {"file", "boresight_ra_deg", "boresight_dec_deg", "roll_deg",
                                        "field_of_view_deg", "limiting_magnitude"};
    for (const QString &key : object.keys())
        if (std::none_of(std::begin(known), std::end(known), [&](const char *k) { return key == QLatin1String(k); }))
            throw bad("catalogue." + key.toStdString(), "unknown key");
    const auto number = [&](const char *key, bool required, double fallback) {
        const QJsonValue v = object.value(QLatin1String(key));
        if (v.isUndefined() && !required)
            return fallback;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            throw bad(std::string("catalogue.") + key, "expected a number");
        return v.toDouble();
    };
    if (!object.value("file").isString() || object.value("file").toString().isEmpty())
        throw bad("catalogue.file", "expected the catalogue file's path");
    std::filesystem::path file = object.value("file").toString().toStdString();
    if (file.is_relative())
        file = std::filesystem::path(layout_path).parent_path() / file;
    CatalogueField field;
    field.boresight_ra_deg = number("boresight_ra_deg", true, 0.0);
    field.boresight_dec_deg = number("boresight_dec_deg", true, 0.0);
    field.roll_deg = number("roll_deg", false, 0.0);
    field.field_of_view_deg = number("field_of_view_deg", true, 0.0);
    field.limiting_magnitude = number("limiting_magnitude", false, 99.0);
    try {
        return catalogueStarsInField(file.string(), field);
    } catch (const files::FileReadError &e) {
        throw bad("catalogue.file", e.what());
    }
}

} // namespace

StarLayout readStarLayoutFile(const std::string &path)
{
    const std::string text = files::readBoundedFile(path, "star layout file");
    files::rejectDuplicateJsonKeys(text, path);
    const auto bad = [&path](const std::string &field, const std::string &why) {
        return std::invalid_argument("star layout " + path + ": " + field + ": " + why);
    };
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw bad("(document)", "not a JSON object: " + error.errorString().toStdString());
    const QJsonObject root = doc.object();
    if (root.value("schema").toString() != QLatin1String("starbench.star_layout"))
        throw bad("schema", "expected \"starbench.star_layout\"");
    if (root.value("version").toDouble() != 1.0)
        throw bad("version", "only version 1 is known");
    StarLayout layout;
    layout.source = StarLayoutSource::File;
    layout.path = path;
    layout.name = root.value("name").isString() ? root.value("name").toString().toStdString() : path;
    if (root.contains("catalogue")) {
        if (root.contains("stars"))
            throw bad("catalogue", "give either \"stars\" or \"catalogue\", not both");
        layout.directions = catalogueDirections(root.value("catalogue"), path, bad);
        if (layout.directions.size() < 2)
            throw bad("catalogue", std::to_string(layout.directions.size())
                                       + " catalogue stars lie in the field: at least 2 are needed");
        return layout;
    }
    const QJsonValue stars = root.value("stars");
    if (!stars.isArray() || stars.toArray().size() < 2)
        throw bad("stars", "expected an array of at least 2 stars");
    const QJsonArray list = stars.toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
        const std::string field = "stars[" + std::to_string(i) + "]";
        const QJsonArray star = list[i].toArray();
        if (!list[i].isArray() || (star.size() != 2 && star.size() != 3))
            throw bad(field, "expected [x_tan, y_tan] or [x, y, z]");
        double v[3] = {0.0, 0.0, 1.0};
        for (qsizetype k = 0; k < star.size(); ++k) {
            if (!star[k].isDouble() || !std::isfinite(star[k].toDouble()))
                throw bad(field, "expected finite numbers");
            v[k] = star[k].toDouble();
        }
        if (!(v[2] > 0.0))
            throw bad(field, "a direction must point into the field (z > 0)");
        // Scaled by its largest component first, so that neither huge nor tiny numbers
        // overflow or vanish in the norm.
        Eigen::Vector3d direction(v[0], v[1], v[2]);
        direction /= direction.cwiseAbs().maxCoeff();
        direction.normalize();
        if (!direction.allFinite() || !(direction.z() > 0.0))
            throw bad(field, "not a direction into the field");
        layout.directions.push_back(direction);
    }
    return layout;
}

} // namespace starbench
