#pragma once

#include "core/analysis/sensitivity.h"

#include <optional>
#include <vector>

namespace starbench::ui {

// The points the sensitivity plots draw, taken from a result (no widgets, so a test can
// compare them with the result's figures).

// Detection probability against magnitude, one point per magnitude of the ladder, with
// its Wilson interval; the level of the limiting magnitude and the limiting magnitude
// itself (absent when the ladder does not cross the level).
struct SensitivityDetectionCurve {
    std::vector<double> magnitude;
    std::vector<double> probability;
    std::vector<double> lower;  // Wilson interval
    std::vector<double> upper;
    double interval_level = 0.95;
    double detection_probability = 0.9;
    std::optional<double> limiting_magnitude;
};

// Throws std::invalid_argument when the result has no magnitudes.
SensitivityDetectionCurve sensitivityDetectionCurve(const SensitivityResult &result);

enum class NeaUnit { Px, Arcsec };

// One series of (magnitude, value) pairs; magnitudes without a value (NaN) are left out.
struct MagnitudeSeries {
    std::vector<double> magnitude;
    std::vector<double> value;
};

// The measured NEA (1 sigma) per axis and the Cramer-Rao bound beside it, in px or in arcsec
// (the bound scaled by the result's pixel angle, as the NEA is).
struct SensitivityNeaCurves {
    NeaUnit unit = NeaUnit::Px;
    MagnitudeSeries nea_x, nea_y, bound_x, bound_y;
};

// Throws std::invalid_argument when the result has no magnitudes.
SensitivityNeaCurves sensitivityNeaCurves(const SensitivityResult &result, NeaUnit unit);

} // namespace starbench::ui
