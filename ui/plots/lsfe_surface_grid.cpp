#include "ui/plots/lsfe_surface_grid.h"

#include "core/analysis/surface_fit.h"
#include "core/geometry/turntable_kinematics.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace starbench::ui {

const LsfeComponent &lsfeComponent(const LsfeResult &lsfe, LsfeComponentId id)
{
    switch (id) {
    case LsfeComponentId::X:
        return lsfe.x;
    case LsfeComponentId::Y:
        return lsfe.y;
    case LsfeComponentId::Total:
        break;
    }
    return lsfe.total;
}

const char *lsfeComponentName(LsfeComponentId id)
{
    switch (id) {
    case LsfeComponentId::X:
        return "X";
    case LsfeComponentId::Y:
        return "Y";
    case LsfeComponentId::Total:
        break;
    }
    return "total angle";
}

LsfePositionAngles lsfePositionAngles(const LsfeResult &lsfe)
{
    const Eigen::Matrix3d sensor_to_table = lsfe.camera.mountingRotation().transpose();
    LsfePositionAngles angles;
    angles.rotation_deg.reserve(lsfe.predicted_vectors.size());
    angles.tilt_deg.reserve(lsfe.predicted_vectors.size());
    for (const Eigen::Vector3d &predicted : lsfe.predicted_vectors) {
        const TableAngles table = tableAnglesForDirection(sensor_to_table * predicted);
        angles.rotation_deg.push_back(table.rotation.inDegrees());
        angles.tilt_deg.push_back(table.tilt.inDegrees());
    }
    return angles;
}

LsfeSurfaceRaster sampleLsfeSurface(const LsfeResult &lsfe, LsfeComponentId id, int columns, int rows)
{
    if (columns < 2 || rows < 2)
        throw std::invalid_argument("LSFE surface: the grid must be at least 2 x 2, got " + std::to_string(columns)
                                    + " x " + std::to_string(rows));
    if (lsfe.predicted_vectors.empty())
        throw std::invalid_argument("LSFE surface: the result has no positions");
    const LsfePositionAngles angles = lsfePositionAngles(lsfe);
    std::vector<double> rotation_rad, tilt_rad;
    for (std::size_t i = 0; i < angles.rotation_deg.size(); ++i) {
        rotation_rad.push_back(Angle::degrees(angles.rotation_deg[i]).inRadians());
        tilt_rad.push_back(Angle::degrees(angles.tilt_deg[i]).inRadians());
    }
    // The analysis accepted this design; its conditioning is not re-judged here.
    const PolynomialSurfaceDesign design(rotation_rad, tilt_rad, lsfe.surface_order,
                                         std::numeric_limits<double>::infinity());
    SurfaceFit fit;
    fit.coefficients = lsfeComponent(lsfe, id).surface_coefficients_arcsec;

    LsfeSurfaceRaster raster;
    const auto [rot_lo, rot_hi] = std::minmax_element(angles.rotation_deg.begin(), angles.rotation_deg.end());
    const auto [tilt_lo, tilt_hi] = std::minmax_element(angles.tilt_deg.begin(), angles.tilt_deg.end());
    raster.rotation_min_deg = *rot_lo;
    raster.rotation_max_deg = *rot_hi;
    raster.tilt_min_deg = *tilt_lo;
    raster.tilt_max_deg = *tilt_hi;
    raster.columns = columns;
    raster.rows = rows;
    raster.values_arcsec.reserve(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
        const double tilt = Angle::degrees(raster.tiltDeg(r)).inRadians();
        for (int c = 0; c < columns; ++c) {
            const double rotation = Angle::degrees(raster.rotationDeg(c)).inRadians();
            raster.values_arcsec.push_back(design.evaluate(fit, rotation, tilt));  // throws on a count mismatch
        }
    }
    const auto [lo, hi] = std::minmax_element(raster.values_arcsec.begin(), raster.values_arcsec.end());
    raster.min_arcsec = *lo;
    raster.max_arcsec = *hi;
    return raster;
}

} // namespace starbench::ui
