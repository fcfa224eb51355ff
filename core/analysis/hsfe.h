#pragma once

#include "core/analysis/confidence.h"
#include "core/analysis/hsfe_scurve.h"
#include "core/analysis/temporal_error.h"
#include "core/units/angle.h"
#include "core/units/pixel_scale.h"

#include <optional>
#include <span>
#include <vector>

namespace starbench {

// The detector axis a route moves the spot along, and the axis its residual measures.
enum class RouteAxis { X, Y };

// One micro-step of an HSFE route: where the spot was commanded (pixels, derived by
// the caller from the table angles), the centroid(s) measured there and the spot energy.
struct RouteStep {
    CentroidSample commanded_px;
    std::vector<CentroidSample> centroids;  // one or more; their mean is used
    double energy_adu = 0.0;                // spot energy (signal above background)
};

struct HsfeRoute {
    RouteAxis axis = RouteAxis::X;
    std::vector<RouteStep> steps;
};

struct HsfeOptions {
    // Order of the polynomial trend (in the commanded position) removed from each
    // route's residual, so that LSFE over the route's length does not leak in.
    int trend_order = 1;
    int harmonics = 1;              // S-curve harmonics: 1, or 2 to add the 2nd
    bool require_both_axes = true;  // throw unless routes cover X and Y
    // Along a route the centroid must move as commanded: the offset (centroid minus
    // commanded position, along and across) may change by at most this many pixels per
    // pixel of commanded motion (beyond 3 standard errors of its fit). A constant offset of
    // any size passes (a principal point off the centre, a tilted mounting), and so does a
    // mounting rotation of 1 deg about the boresight (0.017 px/px); a unit or axis mix-up
    // (arcsec for px, binned pixels, a swapped or mirrored axis) does not.
    double max_motion_error_px_per_px = 0.05;
    int curve_points = 101;         // samples of the fitted S-curve, for plots
    double confidence_level = 0.95;
};

// The residual analysis of one route, with everything a plot of it needs.
struct HsfeRouteAnalysis {
    RouteAxis axis = RouteAxis::X;
    std::vector<double> position_px;      // commanded position along the axis
    std::vector<double> raw_residual_px;  // mean centroid minus commanded, along the axis
    std::vector<double> trend_px;         // the fitted low-order trend
    std::vector<double> residual_px;      // raw residual minus trend
    std::vector<double> phase;            // sub-pixel phase of the commanded position, [0, 1)
    std::vector<double> energy_adu;       // spot energy along the route
    std::vector<double> trend_coefficients;  // in (position - mid) / half length
    double rms_px = 0.0;                  // sqrt(sum residual^2 / dof)
    int degrees_of_freedom = 0;           // steps - (trend order + 1)
};

// One axis of the HSFE (method formulas 2, 3): the mean RMS of its routes, HSFE =
// IFOV * 3 sigma, and the S-curve of the routes' residuals folded over the phase.
struct HsfeAxisResult {
    RouteAxis axis = RouteAxis::X;
    std::vector<int> route_indices;     // into HsfeResult::routes
    double sigma_px = 0.0;              // mean of the route RMS
    double degrees_of_freedom = 0.0;    // sum of the routes' dof
    Angle three_sigma;                  // HSFE
    // Interval of HSFE, arcsec. A route's residual is the detrended S-curve (fixed by the
    // route's phases) plus noise; only the noise varies between runs. With the noise
    // variance s^2 taken from the scatter about the fitted S-curve and the S-curve part's
    // sum of squares S over a route's n steps (dof d), Var(rms^2) = (4 s^2 S + 2 s^4 d) / d^2;
    // the axis's sigma (the mean route RMS) then has Var = sum Var(rms_k) / R^2, and the
    // interval is the chi-square one at the equivalent dof sigma^2 / (2 Var), stored in
    // interval_degrees_of_freedom. With no S-curve it is the pooled dof; a pure S-curve
    // with little noise varies little and its interval is narrow.
    ConfidenceInterval three_sigma_arcsec;
    double interval_degrees_of_freedom = 0.0;
    std::vector<double> folded_phase;   // every route's points, folded
    std::vector<double> folded_residual_px;
    SCurveFit s_curve;
};

struct HsfeResult {
    std::vector<HsfeRouteAnalysis> routes;  // in input order
    std::optional<HsfeAxisResult> x;        // absent only when require_both_axes is off
    std::optional<HsfeAxisResult> y;
    Angle pixel_angle;
    int trend_order = 1;
};

// HSFE from micro-stepped routes (method section 2). Throws std::invalid_argument,
// naming the route (and step), when there are no routes, a route has fewer than
// trend order + 2 steps, a step has no centroid or a non-finite value, a route does
// not move along its declared axis, the centroids do not follow the commanded motion
// (max_motion_error_px_per_px), both axes are required but the routes cover only one, the steps
// do not sample the sub-pixel phase, or an option is out of range.
HsfeResult analyseHsfe(std::span<const HsfeRoute> routes, PixelScale scale, const HsfeOptions &options = {});

} // namespace starbench
