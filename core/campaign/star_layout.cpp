#include "core/campaign/star_layout.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <stdexcept>

namespace starbench {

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
    const QJsonValue stars = root.value("stars");
    if (!stars.isArray() || stars.toArray().size() < 2)
        throw bad("stars", "expected an array of at least 2 stars");
    StarLayout layout;
    layout.source = StarLayoutSource::File;
    layout.path = path;
    layout.name = root.value("name").isString() ? root.value("name").toString().toStdString() : path;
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
