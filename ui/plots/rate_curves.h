#pragma once

#include "core/analysis/rate.h"

#include <string>
#include <vector>

namespace starbench::ui {

// The points the rate plots draw, taken from a result (no widgets, so a test can compare
// them with the result's figures): per axis, in the result's order, one point per rate.
// A figure the analysis left undefined (NaN: too few valid samples) is left out of its
// series, so a series can be shorter than the axis's rates.
struct RateSeries {
    std::vector<double> rate_deg_s;
    std::vector<double> value;
};

struct RateAxisCurves {
    std::string axis;              // "azimuth", "tilt", "both"
    RateSeries mean_lag_arcsec;    // the mean error along the motion
    RateSeries noise_x_arcsec;     // 3 sigma about the fitted motion
    RateSeries noise_y_arcsec;
    RateSeries valid_share;        // tracked samples / samples
};

// Throws std::invalid_argument when the result has no rates.
std::vector<RateAxisCurves> rateCurves(const RateResult &result);

} // namespace starbench::ui
