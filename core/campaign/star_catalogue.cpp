#include "core/campaign/star_catalogue.h"

#include "hal/files/bounded_read.h"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace starbench {
namespace {

std::vector<std::string> splitFields(const std::string &line)
{
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) {
        const auto first = field.find_first_not_of(" \t\r");
        const auto last = field.find_last_not_of(" \t\r");
        out.push_back(first == std::string::npos ? std::string() : field.substr(first, last - first + 1));
    }
    return out;
}

Eigen::Vector3d unitVector(double ra_deg, double dec_deg)
{
    const double ra = ra_deg * std::numbers::pi / 180.0, dec = dec_deg * std::numbers::pi / 180.0;
    return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

} // namespace

std::vector<Eigen::Vector3d> catalogueStarsInField(const std::string &path, const CatalogueField &field)
{
    const auto bad = [&path](const std::string &where, const std::string &why) {
        return std::invalid_argument("star catalogue " + path + ": " + where + ": " + why);
    };
    if (!(field.field_of_view_deg > 0.0 && field.field_of_view_deg < 120.0))
        throw bad("field_of_view_deg", "expected a width in (0, 120) deg");
    if (!(std::abs(field.boresight_dec_deg) <= 90.0) || !std::isfinite(field.boresight_ra_deg)
        || !std::isfinite(field.roll_deg))
        throw bad("boresight", "expected a finite right ascension and roll and a declination in [-90, 90] deg");
    const std::string text = files::readBoundedFile(path, "star catalogue");

    // The sensor frame: Z the boresight, X the local east turned by the roll towards the north.
    const Eigen::Vector3d z = unitVector(field.boresight_ra_deg, field.boresight_dec_deg);
    const double ra0 = field.boresight_ra_deg * std::numbers::pi / 180.0;
    Eigen::Vector3d east(-std::sin(ra0), std::cos(ra0), 0.0);
    const Eigen::Vector3d north = z.cross(east).normalized();
    const double roll = field.roll_deg * std::numbers::pi / 180.0;
    const Eigen::Vector3d x = std::cos(roll) * east + std::sin(roll) * north;
    const Eigen::Vector3d y = z.cross(x);
    const double half_width_tan = std::tan(field.field_of_view_deg * std::numbers::pi / 360.0);

    std::istringstream lines(text);
    std::string line;
    int line_number = 0;
    int ra_column = -1, dec_column = -1, mag_column = -1;
    bool have_header = false;
    std::vector<Eigen::Vector3d> stars;
    while (std::getline(lines, line)) {
        ++line_number;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#')
            continue;
        const std::vector<std::string> fields = splitFields(line);
        const std::string where = "line " + std::to_string(line_number);
        if (!have_header) {
            for (std::size_t k = 0; k < fields.size(); ++k) {
                if (fields[k] == "ra_deg")
                    ra_column = static_cast<int>(k);
                else if (fields[k] == "dec_deg")
                    dec_column = static_cast<int>(k);
                else if (fields[k] == "mag")
                    mag_column = static_cast<int>(k);
            }
            if (ra_column < 0 || dec_column < 0)
                throw bad(where, "the header must name the columns ra_deg and dec_deg");
            if (mag_column < 0 && field.limiting_magnitude < 99.0)
                throw bad(where, "the header names no mag column, and a limiting magnitude is set");
            have_header = true;
            continue;
        }
        const auto number = [&](int column, const char *name) {
            if (column >= static_cast<int>(fields.size()))
                throw bad(where, std::string("no ") + name + " value");
            const std::string &s = fields[static_cast<std::size_t>(column)];
            double value = 0.0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
            if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(value))
                throw bad(where, std::string(name) + ": expected a finite number, got \"" + s + "\"");
            return value;
        };
        const double ra = number(ra_column, "ra_deg");
        const double dec = number(dec_column, "dec_deg");
        if (std::abs(dec) > 90.0)
            throw bad(where, "dec_deg: expected a declination in [-90, 90], got " + fields[static_cast<std::size_t>(dec_column)]);
        if (mag_column >= 0 && number(mag_column, "mag") > field.limiting_magnitude)
            continue;
        const Eigen::Vector3d r = unitVector(ra, dec);
        const Eigen::Vector3d sensor(r.dot(x), r.dot(y), r.dot(z));
        if (sensor.z() > 0.0 && std::abs(sensor.x() / sensor.z()) <= half_width_tan
            && std::abs(sensor.y() / sensor.z()) <= half_width_tan)
            stars.push_back(sensor);
    }
    if (!have_header)
        throw bad("(file)", "no header line naming the columns ra_deg and dec_deg");
    return stars;
}

} // namespace starbench
