#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace starbench {

// Where a sensor's catalogue is looked at: the boresight's right ascension and declination,
// the roll of the sensor's X axis from the local east towards the north about the
// boresight, the square field's full width, and the faintest magnitude the sensor tracks.
struct CatalogueField {
    double boresight_ra_deg = 0.0;
    double boresight_dec_deg = 0.0;
    double roll_deg = 0.0;
    double field_of_view_deg = 20.0;
    double limiting_magnitude = 99.0;
};

// The stars of a sensor's catalogue (a CSV file) inside `field`, as unit vectors in the
// sensor frame (+Z the boresight, +X east rotated by the roll towards north, Y = Z x X).
// The file: a header naming the columns, among them ra_deg and dec_deg (and mag, needed
// when the field has a limiting magnitude), then one star per line; blank lines and
// lines starting with '#' are skipped; other columns are ignored. Read through
// readBoundedFile. Throws std::invalid_argument naming the file, the line and the column
// for a missing column, a value that is not a finite number, a declination outside
// [-90, 90], and files::FileReadError when the file cannot be read.
std::vector<Eigen::Vector3d> catalogueStarsInField(const std::string &path, const CatalogueField &field);

} // namespace starbench
