#include "core/geometry/star_geometry.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

Eigen::Vector3d fromTanPlane(double x_tan, double y_tan)
{
    return Eigen::Vector3d(x_tan, y_tan, 1.0).normalized();
}

double halfFieldTangent(Angle square_field_of_view)
{
    const double fov_deg = square_field_of_view.inDegrees();
    if (!std::isfinite(fov_deg) || !(fov_deg > 0.0 && fov_deg < 180.0))
        throw std::invalid_argument("star geometry: field of view must lie in (0, 180) deg, got " +
                                    std::to_string(fov_deg) + " deg");
    return std::tan(0.5 * square_field_of_view.inRadians());
}

} // namespace

std::vector<Eigen::Vector3d> uniformStarGeometry(int star_count, Angle square_field_of_view,
                                                 std::uint64_t seed)
{
    if (star_count < 1)
        throw std::invalid_argument("star geometry: star count must be at least 1, got " +
                                    std::to_string(star_count));
    const double half_tan = halfFieldTangent(square_field_of_view);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> across(-half_tan, half_tan);
    std::vector<Eigen::Vector3d> stars;
    for (int i = 0; i < star_count; ++i) {
        const double x_tan = across(rng);
        stars.push_back(fromTanPlane(x_tan, across(rng)));
    }
    return stars;
}

std::vector<Eigen::Vector3d> thirteenStarGeometry(Angle square_field_of_view, double outer_fraction,
                                                  double inner_fraction)
{
    if (!(inner_fraction > 0.0 && inner_fraction < outer_fraction && outer_fraction <= 1.0))
        throw std::invalid_argument("13-star pattern: need 0 < inner (" + std::to_string(inner_fraction)
                                    + ") < outer (" + std::to_string(outer_fraction) + ") <= 1 of the half-field");
    const double half_tan = halfFieldTangent(square_field_of_view);
    std::vector<Eigen::Vector3d> stars{fromTanPlane(0.0, 0.0)};
    for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
            stars.push_back(fromTanPlane(inner_fraction * sx * half_tan, inner_fraction * sy * half_tan));
    for (int gx = -1; gx <= 1; ++gx)
        for (int gy = -1; gy <= 1; ++gy)
            if (gx != 0 || gy != 0)
                stars.push_back(fromTanPlane(outer_fraction * gx * half_tan, outer_fraction * gy * half_tan));
    return stars;
}

} // namespace starbench
