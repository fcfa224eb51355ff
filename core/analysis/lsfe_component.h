#pragma once

#include "core/analysis/lsfe.h"
#include "core/analysis/surface_fit.h"

#include <span>
#include <vector>

namespace starbench {

// Steps 3-5 of the LSFE method for one error component: BE = mean theta, sigma = std
// theta (n - 1), the surface fit theta-hat and delta-theta, T = std delta-theta (n - 1,
// as formula 11 is a plain std), LSFE = sqrt(sigma^2 - T^2), and their confidence
// intervals (see LsfeComponent; the LSFE interval is centred on
// sqrt(LSFE^2 - (p - 1) T^2 / (N - p)), the field's figure without the noise the surface
// takes up, docs/METHOD-NOTES.md). Used by analyseLsfe for the total angle and the X and Y
// components.
//
// `extra_influence`, when given, adds to each statistic's influence values (sigma^2, T^2,
// LSFE^2 in that order, N values each, in the units of the statistic times N - 1) the
// part that comes through a camera estimated from the same positions (analyseLsfe).
struct LsfeExtraInfluence {
    std::vector<double> sigma2, t2, lsfe2;
};
LsfeComponent analyseLsfeComponent(std::vector<double> theta_arcsec, const PolynomialSurfaceDesign &surface,
                                   double confidence_level, const LsfeExtraInfluence *extra_influence = nullptr);

// sigma^2, T^2 and LSFE^2 (arcsec^2) of one component's values, as analyseLsfeComponent
// computes them, without the intervals.
struct LsfeStatistics {
    double sigma2 = 0.0, t2 = 0.0, lsfe2 = 0.0;
};
LsfeStatistics lsfeStatistics(std::span<const double> theta_arcsec, const PolynomialSurfaceDesign &surface);

} // namespace starbench
