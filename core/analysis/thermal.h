#pragma once

#include "core/analysis/confidence.h"

#include <limits>
#include <string>
#include <vector>

namespace starbench {

// Thermal stability: the bias of the spot against the sensor's temperature, the
// thermo-elastic error of ECSS-E-ST-60-20C (extends the method: docs/METHOD-NOTES.md,
// "Thermal stability"). A chamber steps through a profile of plateaus; at each, once the
// sensor has settled, the star is measured at a few fixed field positions, K captures each.

// One step: a field position on one plateau.
struct ThermalStep {
    int plateau = 0;                 // the profile's order, 0..
    double setpoint_c = 0.0;         // the plateau's chamber setpoint
    int position = 0;                // field position, 0..
    double sensor_temperature_c = 0.0;  // the sensor's temperature during the captures
    std::vector<double> x_px;        // the captures' centroids
    std::vector<double> y_px;
};

struct ThermalOptions {
    double confidence_level = 0.95;
    // Two plateaus at the same temperature: setpoints within this of each other.
    double same_temperature_c = 0.01;
};

// One detector axis.
struct ThermalAxis {
    // Linear: bias = a_p + b (T - T0) + h [down leg], a_p per field position; b is the
    // coefficient. The leg term (present when the profile has both legs) keeps a
    // hysteresis out of the coefficient.
    double coefficient_arcsec_per_c = std::numeric_limits<double>::quiet_NaN();
    ConfidenceInterval coefficient_interval;
    double linear_rms_arcsec = std::numeric_limits<double>::quiet_NaN();  // of the residuals
    // Quadratic: the same with c (T - T0)^2; b is then the slope at T0.
    double quadratic_slope_arcsec_per_c = std::numeric_limits<double>::quiet_NaN();
    double quadratic_arcsec_per_c2 = std::numeric_limits<double>::quiet_NaN();
    ConfidenceInterval quadratic_interval;  // of c
    double quadratic_rms_arcsec = std::numeric_limits<double>::quiet_NaN();
    // Down leg minus up leg at the same setpoint and position, each difference corrected
    // by b times their temperature difference; the mean of the differences and its
    // t interval. NaN with no setpoint on both legs.
    double hysteresis_arcsec = std::numeric_limits<double>::quiet_NaN();
    ConfidenceInterval hysteresis_interval;
};

// One plateau, over its positions.
struct ThermalPlateau {
    int plateau = 0;
    double setpoint_c = 0.0;
    double sensor_temperature_c = 0.0;  // mean over its steps
    bool down_leg = false;              // below the plateau before it (or after a step down)
    double bias_x_arcsec = 0.0;         // mean bias over positions
    double bias_y_arcsec = 0.0;
};

struct ThermalResult {
    ThermalAxis x;
    ThermalAxis y;
    std::vector<ThermalPlateau> plateaus;  // the profile's order
    int positions = 0;
    double reference_temperature_c = 0.0;  // T0: the first plateau's sensor temperature
    double pixel_angle_arcsec = 0.0;
    int hysteresis_pairs = 0;              // position-setpoint pairs seen on both legs
    double degrees_of_freedom = 0.0;       // of the linear fit's residuals
    std::vector<std::string> notes;
};

// The analysis. The bias of a step is its mean centroid minus its position's first
// plateau, in arcsec (pixel_angle_arcsec per px). Throws std::invalid_argument for no
// steps, a step with no captures or x and y of different lengths, a non-finite value, a
// non-positive pixel angle, a level outside (0, 1), fewer than two distinct temperatures,
// or a position missing from a plateau.
ThermalResult analyseThermal(const std::vector<ThermalStep> &steps, double pixel_angle_arcsec,
                             const ThermalOptions &options = {});

} // namespace starbench
