#pragma once

#include "core/units/angle.h"

#include <cstdint>
#include <Eigen/Core>
#include <vector>

// Star layouts of a static star simulator: unit star directions in the sensor frame
// (+Z boresight), for the simulated bench and the error budget's geometry alike.
namespace starbench {

// `star_count` stars spread uniformly over a square field of view, i.e. uniformly over
// the detector (uniform in x/z and y/z within +-tan(FOV/2)), from a seeded generator.
// Throws std::invalid_argument for star_count < 1 or a FOV outside (0, 180) deg.
std::vector<Eigen::Vector3d> uniformStarGeometry(int star_count, Angle square_field_of_view,
                                                 std::uint64_t seed);

// The 13-star case of the static simulator (method 1.1). The paper gives only the count,
// so StarBench assumes a symmetric pattern: the boresight, 4 stars at +-0.4 of the
// half-field on the diagonals and 8 on a ring of 3 x 3 grid points at +-0.8 (corners and
// edge midpoints), in detector (tan-plane) coordinates.
// `outer_fraction` and `inner_fraction` move the two rings (a static simulator whose
// stars are spread wider); 0 < inner < outer <= 1.
std::vector<Eigen::Vector3d> thirteenStarGeometry(Angle square_field_of_view, double outer_fraction = 0.8,
                                                  double inner_fraction = 0.4);

} // namespace starbench
