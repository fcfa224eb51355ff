#pragma once

#include "core/analysis/lsfe.h"
#include "core/analysis/surface_fit.h"

#include <vector>

namespace starbench {

// Steps 3-5 of the LSFE method for one error component: BE = mean theta, sigma = std
// theta (n - 1), the surface fit theta-hat and delta-theta, T = std delta-theta (n - 1,
// as formula 11 is a plain std), LSFE = sqrt(sigma^2 - T^2), and their confidence
// intervals. Used by analyseLsfe for the total angle and the X and Y components.
LsfeComponent analyseLsfeComponent(std::vector<double> theta_arcsec, const PolynomialSurfaceDesign &surface,
                                   double confidence_level);

} // namespace starbench
