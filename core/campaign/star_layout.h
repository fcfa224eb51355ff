#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace starbench {

// The star layout behind the roll (Z) figure of the combination: a model, stated, never
// measured. Uniform: `combination.stars` stars drawn uniformly over the detector from a
// seeded generator. File: the directions of a sensor's own catalogue field or geometry
// file (readStarLayoutFile); the combination then uses its star count.
enum class StarLayoutSource { Uniform, File };

struct StarLayout {
    StarLayoutSource source = StarLayoutSource::Uniform;
    std::uint64_t seed = 1;                   // Uniform: of the generator
    std::string path;                         // File: as given
    std::string name;                         // File: its "name", or the path
    std::vector<Eigen::Vector3d> directions;  // File: unit vectors, sensor frame (+Z boresight)
};

// Reads a layout file (schema "starbench.star_layout", version 1):
//   { "schema": "starbench.star_layout", "version": 1, "name": "STR-9 field 12",
//     "stars": [[x_tan, y_tan], [x, y, z], ...] }
// each star either by its tangent-plane coordinates (x/z, y/z) or by a direction vector
// (normalised here; z > 0). Or, instead of "stars", the sensor's own catalogue:
//   "catalogue": { "file": "field.csv", "boresight_ra_deg": 83.8, "boresight_dec_deg": -5.4,
//                  "roll_deg": 0, "field_of_view_deg": 20, "limiting_magnitude": 6.0 }
// whose stars in that field are the layout (catalogueStarsInField; a relative file is
// relative to the layout file). Read through json::readJsonObjectFile, duplicate keys
// refused. Throws json::JsonFieldError ("layout.json: stars[1]: expected [x_tan, y_tan] or
// [x, y, z] …, got z -1") for fewer than 2 stars, a star that is not 2 or 3 finite numbers,
// a direction with z <= 0, a bad catalogue or one that cannot be read, fewer than 2 of its
// stars in the field, or a wrong schema or version; and std::invalid_argument "cannot read
// star layout file PATH: reason" when the layout file itself cannot be read.
StarLayout readStarLayoutFile(const std::string &path);

} // namespace starbench
