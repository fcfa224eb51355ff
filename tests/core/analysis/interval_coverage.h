#pragma once

// Monte Carlo coverage of the 95 % intervals of TE, HSFE and LSFE: seeded synthetic
// samples with a known truth are put through the analyses' own reduction functions
// (temporalErrorFromPositions, analyseHsfe, analyseLsfe), and the share of draws whose
// interval holds the truth is counted. Used by interval_coverage_test.cpp (a few hundred
// draws per case) and by the analysis benchmark (the longer sweep).

#include "core/analysis/hsfe.h"
#include "core/analysis/lsfe.h"
#include "core/analysis/temporal_error.h"

#include "spatial_synthetic.h"

#include <random>
#include <vector>

namespace starbench::coverage {

inline bool holds(const ConfidenceInterval &interval, double truth)
{
    return interval.lower <= truth && truth <= interval.upper;
}

struct AxisCoverage {
    int draws = 0;
    int covered_x = 0;
    int covered_y = 0;
    // The former normal-theory interval (chi-square at the sampling dof), for comparison.
    int former_x = 0;
    int former_y = 0;
    double x() const { return covered_x / static_cast<double>(draws); }
    double y() const { return covered_y / static_cast<double>(draws); }
    double formerX() const { return former_x / static_cast<double>(draws); }
    double formerY() const { return former_y / static_cast<double>(draws); }
};

// Single-star TE: each draw takes `positions` positions of the field, whose sigma varies
// between positions as sigma0 (1 + spread (2u - 1)), u uniform (so the field's mean sigma
// is sigma0), and `samples` centroids at each. Truth: 3 x IFOV x sigma0 per axis.
struct TeCase {
    int positions = 100;
    int samples = 50;
    double sigma_x_px = 0.005;
    double sigma_y_px = 0.0077;
    double spread = 0.3;  // relative half-range of sigma_i over the field
};

inline AxisCoverage teCoverage(const TeCase &c, int draws, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double ifov = synthetic::kScale.pixelAngle().inArcseconds();
    AxisCoverage out;
    out.draws = draws;
    for (int d = 0; d < draws; ++d) {
        std::vector<std::vector<CentroidSample>> positions(static_cast<std::size_t>(c.positions));
        for (auto &p : positions) {
            const double sx = c.sigma_x_px * (1.0 + c.spread * u(rng));
            const double sy = c.sigma_y_px * (1.0 + c.spread * u(rng));
            for (int k = 0; k < c.samples; ++k)
                p.push_back({800.0 + sx * unit(rng), 900.0 + sy * unit(rng)});
        }
        const SingleStarTemporalError te = temporalErrorFromPositions(positions, synthetic::kScale);
        out.covered_x += holds(te.three_sigma_figures.x.interval_arcsec, 3.0 * ifov * c.sigma_x_px) ? 1 : 0;
        out.covered_y += holds(te.three_sigma_figures.y.interval_arcsec, 3.0 * ifov * c.sigma_y_px) ? 1 : 0;
        out.former_x += holds(sigmaConfidenceInterval(te.three_sigma.x.inArcseconds(), te.degrees_of_freedom),
                              3.0 * ifov * c.sigma_x_px) ? 1 : 0;
        out.former_y += holds(sigmaConfidenceInterval(te.three_sigma.y.inArcseconds(), te.degrees_of_freedom),
                              3.0 * ifov * c.sigma_y_px) ? 1 : 0;
    }
    return out;
}

// HSFE: the method's six routes (320 steps of 10") with an S-curve and white noise per
// step. The routes are fixed, so only the noise varies between draws; the truth of a
// route is its expected RMS, sqrt(rms0^2 + noise^2) with rms0 the route's noise-free RMS
// (the detrended S-curve through the same analysis), and the axis's truth 3 x IFOV x the
// mean of its routes' truths.
struct HsfeCase {
    double amplitude_px = 0.02;
    double noise_px = 0.005;
};

inline AxisCoverage hsfeCoverage(const HsfeCase &c, int draws, unsigned seed)
{
    std::mt19937_64 rng(seed);
    synthetic::SyntheticRouteSpec spec;
    spec.amplitude_px = c.amplitude_px;
    spec.trend_slope = 0.001;
    spec.noise_px = 0.0;
    const HsfeResult clean = analyseHsfe(synthetic::makeSixRoutes(spec, rng), synthetic::kScale);
    const double ifov = synthetic::kScale.pixelAngle().inArcseconds();
    auto truthOf = [&](const HsfeAxisResult &axis) {
        double sum = 0.0;
        for (int index : axis.route_indices) {
            const double rms0 = clean.routes[static_cast<std::size_t>(index)].rms_px;
            sum += std::sqrt(rms0 * rms0 + c.noise_px * c.noise_px);
        }
        return 3.0 * ifov * sum / static_cast<double>(axis.route_indices.size());
    };
    const double truth_x = truthOf(*clean.x);
    const double truth_y = truthOf(*clean.y);
    spec.noise_px = c.noise_px;
    AxisCoverage out;
    out.draws = draws;
    for (int d = 0; d < draws; ++d) {
        const HsfeResult r = analyseHsfe(synthetic::makeSixRoutes(spec, rng), synthetic::kScale);
        out.covered_x += holds(r.x->three_sigma_arcsec, truth_x) ? 1 : 0;
        out.covered_y += holds(r.y->three_sigma_arcsec, truth_y) ? 1 : 0;
        out.former_x += holds(sigmaConfidenceInterval(r.x->three_sigma.inArcseconds(), r.x->degrees_of_freedom),
                              truth_x) ? 1 : 0;
        out.former_y += holds(sigmaConfidenceInterval(r.y->three_sigma.inArcseconds(), r.y->degrees_of_freedom),
                              truth_y) ? 1 : 0;
    }
    return out;
}

// LSFE: each draw is a new grid of `positions` positions drawn uniformly over +-9 deg,
// `samples` centroids each with Gaussian noise, through a misaligned camera with a
// smooth distortion, analysed with the camera estimation on (the default). Truth: the
// same analysis of a grid of `truth_positions` positions with the same noise (the figure
// over the whole field: its sampling error is a few percent of one draw's).
struct LsfeCase {
    int positions = 500;
    int samples = 5;
    double noise_px = 0.02;
    synthetic::SyntheticDistortion distortion{0.1, 0.03};
    int truth_positions = 100000;
};

struct LsfeCoverage {
    int draws = 0;
    int covered_x = 0, covered_y = 0, covered_total = 0;
    int former_x = 0, former_y = 0, former_total = 0;  // chi-square at N - 1, for comparison
    double truth_x = 0.0, truth_y = 0.0, truth_total = 0.0;
    double x() const { return covered_x / static_cast<double>(draws); }
    double y() const { return covered_y / static_cast<double>(draws); }
    double total() const { return covered_total / static_cast<double>(draws); }
    double formerX() const { return former_x / static_cast<double>(draws); }
    double formerY() const { return former_y / static_cast<double>(draws); }
    double formerTotal() const { return former_total / static_cast<double>(draws); }
};

inline PinholeCamera misalignedCamera()
{
    PinholeCamera truth = synthetic::nominalPinhole();
    truth.focal_length_px *= 1.002;
    truth.mounting_rotation_rad = Eigen::Vector3d(30.0, -20.0, 60.0) * Angle::kRadPerArcsec;
    return truth;
}

inline LsfeCoverage lsfeCoverage(const LsfeCase &c, int draws, unsigned seed)
{
    const LsfeInstrument instrument{synthetic::kNominalCamera, synthetic::kScale};
    const PinholeCamera camera = misalignedCamera();
    const LsfeResult truth = analyseLsfe(
        synthetic::makeGrid(c.truth_positions, c.samples, camera, c.distortion, c.noise_px, seed + 1000003u).positions,
        instrument);
    LsfeCoverage out;
    out.draws = draws;
    out.truth_x = truth.x.lsfe.inArcseconds();
    out.truth_y = truth.y.lsfe.inArcseconds();
    out.truth_total = truth.total.lsfe.inArcseconds();
    for (int d = 0; d < draws; ++d) {
        const auto grid = synthetic::makeGrid(c.positions, c.samples, camera, c.distortion, c.noise_px,
                                              seed + static_cast<unsigned>(d));
        const LsfeResult r = analyseLsfe(grid.positions, instrument);
        out.covered_x += holds(r.x.lsfe_arcsec, out.truth_x) ? 1 : 0;
        out.covered_y += holds(r.y.lsfe_arcsec, out.truth_y) ? 1 : 0;
        out.covered_total += holds(r.total.lsfe_arcsec, out.truth_total) ? 1 : 0;
        const double former_dof = c.positions - 1.0;
        out.former_x += holds(sigmaConfidenceInterval(r.x.lsfe.inArcseconds(), former_dof), out.truth_x) ? 1 : 0;
        out.former_y += holds(sigmaConfidenceInterval(r.y.lsfe.inArcseconds(), former_dof), out.truth_y) ? 1 : 0;
        out.former_total +=
            holds(sigmaConfidenceInterval(r.total.lsfe.inArcseconds(), former_dof), out.truth_total) ? 1 : 0;
    }
    return out;
}

} // namespace starbench::coverage
