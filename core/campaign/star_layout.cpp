#include "core/campaign/star_layout.h"

#include "core/campaign/star_catalogue.h"

#include "core/json/json_reader.h"

#include "hal/files/bounded_read.h"

#include <QJsonArray>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace starbench {
namespace {

using json::JsonObjectReader;

constexpr const char *kStarExpected = "[x_tan, y_tan] or [x, y, z] of finite numbers, z above 0";

// The "catalogue" object: a sensor's catalogue file (relative to the layout file) and the
// field it is looked at in (CatalogueField).
std::vector<Eigen::Vector3d> catalogueDirections(JsonObjectReader catalogue, const std::string &layout_path)
{
    catalogue.refuseUnknown(
        {"file", "boresight_ra_deg", "boresight_dec_deg", "roll_deg", "field_of_view_deg", "limiting_magnitude"});
    std::filesystem::path file = catalogue.string("file", true);
    if (file.is_relative())
        file = std::filesystem::path(layout_path).parent_path() / file;
    CatalogueField field;
    field.boresight_ra_deg = catalogue.number("boresight_ra_deg", json::Range::any("deg"));
    field.boresight_dec_deg = catalogue.number("boresight_dec_deg", json::Range::any("deg"));
    field.roll_deg = catalogue.optionalNumber("roll_deg", json::Range::any("deg")).value_or(0.0);
    field.field_of_view_deg = catalogue.number("field_of_view_deg", json::Range::any("deg"));
    field.limiting_magnitude = catalogue.optionalNumber("limiting_magnitude").value_or(99.0);
    try {
        return catalogueStarsInField(file.string(), field);
    } catch (const files::FileReadError &e) {
        catalogue.fail("file", "a catalogue file that can be read", e.what());
    }
}

// One star of "stars": its tangent-plane coordinates or a direction, as a unit vector.
Eigen::Vector3d starDirection(const json::JsonArrayReader &stars, std::size_t index)
{
    const QJsonValue value = stars.at(index);
    const QJsonArray star = value.toArray();
    if (!value.isArray() || (star.size() != 2 && star.size() != 3))
        stars.fail(index, kStarExpected, json::describeValue(value));
    double v[3] = {0.0, 0.0, 1.0};
    for (qsizetype k = 0; k < star.size(); ++k) {
        if (!star[k].isDouble() || !std::isfinite(star[k].toDouble()))
            stars.fail(index, kStarExpected, "an element " + json::describeValue(star[k]));
        v[k] = star[k].toDouble();
    }
    if (!(v[2] > 0.0))
        stars.fail(index, kStarExpected, "z " + json::formatNumber(v[2]));
    // Scaled by its largest component first, so that neither huge nor tiny numbers
    // overflow or vanish in the norm.
    Eigen::Vector3d direction(v[0], v[1], v[2]);
    direction /= direction.cwiseAbs().maxCoeff();
    direction.normalize();
    if (!direction.allFinite() || !(direction.z() > 0.0))
        stars.fail(index, kStarExpected, "no direction into the field");
    return direction;
}

} // namespace

StarLayout readStarLayoutFile(const std::string &path)
{
    JsonObjectReader root = json::readJsonObjectFile(path, "star layout file", path);
    if (const std::string schema = root.string("schema"); schema != "starbench.star_layout")
        root.fail("schema", "\"starbench.star_layout\"", "\"" + schema + "\"");
    if (const int version = root.integer("version"); version != 1)
        root.fail("version", "1, the version this build reads", std::to_string(version));
    StarLayout layout;
    layout.source = StarLayoutSource::File;
    layout.path = path;
    layout.name = root.optionalString("name").value_or(path);
    if (root.has("catalogue")) {
        if (root.has("stars"))
            root.fail("stars", "either \"stars\" or \"catalogue\", not both", "both");
        layout.directions = catalogueDirections(root.object("catalogue"), path);
        if (layout.directions.size() < 2)
            root.fail("catalogue", "a field holding at least 2 catalogue stars",
                      std::to_string(layout.directions.size()) + " catalogue stars in the field");
        return layout;
    }
    const json::JsonArrayReader stars = root.array("stars");
    if (stars.size() < 2)
        root.fail("stars", "an array of at least 2 stars", std::to_string(stars.size()) + " stars");
    for (std::size_t i = 0; i < stars.size(); ++i)
        layout.directions.push_back(starDirection(stars, i));
    return layout;
}

} // namespace starbench
