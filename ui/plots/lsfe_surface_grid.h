#pragma once

#include "core/analysis/lsfe.h"

#include <vector>

namespace starbench::ui {

enum class LsfeComponentId { Total, X, Y };

const LsfeComponent &lsfeComponent(const LsfeResult &lsfe, LsfeComponentId id);
const char *lsfeComponentName(LsfeComponentId id);  // "total angle", "X", "Y"

// The table angles of every LSFE position, recovered from its predicted vector (the
// table direction through the mounting rotation of the camera the result used).
struct LsfePositionAngles {
    std::vector<double> rotation_deg;
    std::vector<double> tilt_deg;
};
LsfePositionAngles lsfePositionAngles(const LsfeResult &lsfe);

// The fitted error surface f(rotation, tilt) of one component sampled on a regular grid
// of `columns` x `rows` nodes over the table-angle region of the positions, the first and
// last node of each axis on the region's edges (so every position lies between nodes),
// row 0 at the lowest tilt, values in arcsec (row-major).
struct LsfeSurfaceRaster {
    double rotation_min_deg = 0.0, rotation_max_deg = 0.0;
    double tilt_min_deg = 0.0, tilt_max_deg = 0.0;
    int columns = 0;
    int rows = 0;
    std::vector<double> values_arcsec;
    double min_arcsec = 0.0;
    double max_arcsec = 0.0;

    double rotationStepDeg() const { return (rotation_max_deg - rotation_min_deg) / (columns - 1); }
    double tiltStepDeg() const { return (tilt_max_deg - tilt_min_deg) / (rows - 1); }
    double rotationDeg(int column) const { return rotation_min_deg + column * rotationStepDeg(); }
    double tiltDeg(int row) const { return tilt_min_deg + row * tiltStepDeg(); }
};

// Evaluates the result's surface coefficients with the design the analysis used (same
// positions, same order). Throws std::invalid_argument when the result has no positions,
// its coefficients do not match its surface order, or the grid is smaller than 2 x 2.
LsfeSurfaceRaster sampleLsfeSurface(const LsfeResult &lsfe, LsfeComponentId id, int columns, int rows);

} // namespace starbench::ui
