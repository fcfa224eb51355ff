#include "core/analysis/hsfe.h"

#include "spatial_synthetic.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace starbench {
namespace {

using synthetic::kScale;
using synthetic::makeRoute;
using synthetic::makeSixRoutes;
using synthetic::SyntheticRouteSpec;

void expectThrowsMentioning(const std::function<void()> &call, const std::string &needle)
{
    try {
        call();
        FAIL() << "expected std::invalid_argument mentioning '" << needle << "'";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// A sine S-curve of amplitude A has an RMS of A / sqrt(2) over the phase.
constexpr double kAmplitudePx = 0.02;
const double kSCurveRmsPx = kAmplitudePx / std::numbers::sqrt2;

TEST(Hsfe, recoversTheRmsOfAnInjectedSCurve)
{
    std::mt19937_64 rng(31);
    SyntheticRouteSpec spec;
    spec.noise_px = 0.002;
    const auto routes = makeSixRoutes(spec, rng);
    const HsfeResult hsfe = analyseHsfe(routes, kScale);
    ASSERT_TRUE(hsfe.x && hsfe.y);
    for (const HsfeAxisResult *axis : {&*hsfe.x, &*hsfe.y}) {
        EXPECT_EQ(axis->route_indices.size(), 3u);
        EXPECT_NEAR(axis->sigma_px, kSCurveRmsPx, 0.05 * kSCurveRmsPx);
        EXPECT_NEAR(axis->three_sigma.inArcseconds(), 3.0 * axis->sigma_px * 35.15625, 1e-9);
        EXPECT_LT(axis->three_sigma_arcsec.lower, axis->three_sigma.inArcseconds());
        EXPECT_GT(axis->three_sigma_arcsec.upper, axis->three_sigma.inArcseconds());
        // The folded S-curve: amplitude and phase of the injected sine.
        EXPECT_NEAR(axis->s_curve.amplitude_px[0], kAmplitudePx, 0.05 * kAmplitudePx);
        EXPECT_NEAR(axis->s_curve.phase_rad[0], spec.phase_rad, 0.05);
        EXPECT_NEAR(axis->s_curve.residual_rms_px, spec.noise_px, 0.0005);
        EXPECT_EQ(axis->folded_phase.size(), 3u * 320u);
    }
}

TEST(Hsfe, removesALinearTrendBeforeTakingTheRms)
{
    std::mt19937_64 rng(32);
    SyntheticRouteSpec spec;
    spec.noise_px = 0.002;
    spec.trend_offset_px = 0.4;
    spec.trend_slope = 0.003;  // 0.27 px of LSFE-like drift over the 91 px route
    const auto routes = makeSixRoutes(spec, rng);
    const HsfeResult hsfe = analyseHsfe(routes, kScale);
    EXPECT_NEAR(hsfe.x->sigma_px, kSCurveRmsPx, 0.05 * kSCurveRmsPx);
    EXPECT_NEAR(hsfe.y->sigma_px, kSCurveRmsPx, 0.05 * kSCurveRmsPx);
    EXPECT_NEAR(hsfe.routes[0].trend_px.front(), 0.4, 0.01);
    // Without the trend removal the drift would dominate.
    HsfeOptions no_trend;
    no_trend.trend_order = 0;
    EXPECT_GT(analyseHsfe(routes, kScale, no_trend).x->sigma_px, 3.0 * kSCurveRmsPx);
}

TEST(Hsfe, fitsTheSecondHarmonicWhenAsked)
{
    std::mt19937_64 rng(33);
    SyntheticRouteSpec spec;
    spec.amplitude2_px = 0.008;
    spec.phase2_rad = -1.0;
    spec.noise_px = 0.001;
    const auto routes = makeSixRoutes(spec, rng);
    HsfeOptions options;
    options.harmonics = 2;
    const HsfeResult hsfe = analyseHsfe(routes, kScale, options);
    const SCurveFit &s = hsfe.x->s_curve;
    ASSERT_EQ(s.amplitude_px.size(), 2u);
    EXPECT_NEAR(s.amplitude_px[0], 0.02, 0.001);
    EXPECT_NEAR(s.amplitude_px[1], 0.008, 0.0005);
    EXPECT_NEAR(s.phase_rad[1], -1.0, 0.1);
    EXPECT_NEAR(s.model_rms_px, std::sqrt(0.5 * (0.02 * 0.02 + 0.008 * 0.008)), 0.001);
    EXPECT_EQ(s.curve_px.size(), 101u);
    EXPECT_NEAR(s.curve_px[25], s.evaluate(0.25), 1e-15);
}

TEST(Hsfe, carriesThePerRouteIntermediatesForPlots)
{
    std::mt19937_64 rng(34);
    SyntheticRouteSpec spec;
    spec.steps = 50;
    spec.centroids_per_step = 4;
    spec.noise_px = 0.004;
    const auto routes = makeSixRoutes(spec, rng);
    const HsfeResult hsfe = analyseHsfe(routes, kScale);
    ASSERT_EQ(hsfe.routes.size(), 6u);
    const HsfeRouteAnalysis &r = hsfe.routes[4];
    EXPECT_EQ(r.axis, RouteAxis::X);
    EXPECT_EQ(r.position_px.size(), 50u);
    EXPECT_EQ(r.energy_adu.size(), 50u);
    EXPECT_EQ(r.degrees_of_freedom, 48);
    EXPECT_NEAR(r.position_px[1] - r.position_px[0], 10.0 / 35.15625, 1e-12);
    EXPECT_NEAR(r.energy_adu[0], routes[4].steps[0].energy_adu, 1e-12);
    for (std::size_t i = 0; i < r.phase.size(); ++i) {
        EXPECT_GE(r.phase[i], 0.0);
        EXPECT_LT(r.phase[i], 1.0);
        EXPECT_NEAR(r.raw_residual_px[i] - r.trend_px[i], r.residual_px[i], 1e-15);
    }
}

TEST(Hsfe, rejectsARouteTooShortForItsTrend)
{
    std::mt19937_64 rng(35);
    SyntheticRouteSpec spec;
    auto routes = makeSixRoutes(spec, rng);
    routes[2].steps.resize(2);
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 2 has 2 steps");
}

TEST(Hsfe, rejectsRoutesAllOnOneAxisWhenBothAreNeeded)
{
    std::mt19937_64 rng(36);
    SyntheticRouteSpec spec;
    std::vector<HsfeRoute> routes{makeRoute(spec, rng), makeRoute(spec, rng)};
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "all 2 routes are along X");
    HsfeOptions one_axis;
    one_axis.require_both_axes = false;
    const HsfeResult hsfe = analyseHsfe(routes, kScale, one_axis);
    EXPECT_TRUE(hsfe.x.has_value());
    EXPECT_FALSE(hsfe.y.has_value());
}

TEST(Hsfe, rejectsNonFiniteSamplesNamingTheStep)
{
    std::mt19937_64 rng(37);
    auto routes = makeSixRoutes({}, rng);
    routes[3].steps[17].centroids[0].y_px = std::numeric_limits<double>::quiet_NaN();
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 3, step 17, centroid 0");
    routes = makeSixRoutes({}, rng);
    routes[1].steps[5].energy_adu = std::numeric_limits<double>::infinity();
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 1, step 5");
    routes = makeSixRoutes({}, rng);
    routes[0].steps[9].centroids.clear();
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 0, step 9 has no centroid");
}

TEST(Hsfe, rejectsMismatchedUnitsAndAxes)
{
    std::mt19937_64 rng(38);
    auto routes = makeSixRoutes({}, rng);
    // Commanded positions given in arcsec instead of pixels.
    for (auto &step : routes[4].steps)
        step.commanded_px.x_px *= 35.15625;
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 4: the centroids do not follow");
    // A route declared along X that moves along Y.
    routes = makeSixRoutes({}, rng);
    routes[0].axis = RouteAxis::X;
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "route 0 is declared along X");
    EXPECT_THROW(analyseHsfe(std::vector<HsfeRoute>{}, kScale), std::invalid_argument);
}

// Every centroid of every route moved by `map` (a sensor that sees the bench differently
// from what the plan commanded).
template <typename Map>
std::vector<HsfeRoute> mapped(std::vector<HsfeRoute> routes, Map map)
{
    for (HsfeRoute &route : routes)
        for (RouteStep &step : route.steps)
            for (CentroidSample &c : step.centroids) {
                const Eigen::Vector2d p = map(Eigen::Vector2d(c.x_px, c.y_px));
                c = {p.x(), p.y()};
            }
    return routes;
}

// A principal point 30 px off and a mounting rotated by 1 deg about the boresight move
// every centroid tens of pixels from its commanded position, smoothly: the trend
// removal takes that out and the HSFE is the S-curve's (cos 1 deg of it along the axis).
TEST(Hsfe, aPrincipalPointOffsetAndAMountingRotationAnalyseCorrectly)
{
    std::mt19937_64 rng(40);
    SyntheticRouteSpec spec;
    spec.noise_px = 0.002;
    const auto routes = makeSixRoutes(spec, rng);
    const HsfeResult reference = analyseHsfe(routes, kScale);
    const Eigen::Rotation2Dd roll(Angle::degrees(1.0).inRadians());
    const Eigen::Vector2d centre(1023.5, 1023.5), principal_offset(30.0, -20.0);
    const auto seen = mapped(routes, [&](const Eigen::Vector2d &p) -> Eigen::Vector2d {
        return centre + principal_offset + roll * (p - centre);
    });
    // The largest offset of a step from its commanded position, in pixels.
    double largest_offset_px = 0.0;
    for (std::size_t r = 0; r < routes.size(); ++r)
        for (std::size_t i = 0; i < routes[r].steps.size(); ++i) {
            const CentroidSample &c = seen[r].steps[i].centroids[0];
            const CentroidSample &o = routes[r].steps[i].commanded_px;
            largest_offset_px = std::max(largest_offset_px, std::hypot(c.x_px - o.x_px, c.y_px - o.y_px));
        }
    EXPECT_GT(largest_offset_px, 30.0);
    const HsfeResult hsfe = analyseHsfe(seen, kScale);
    ASSERT_TRUE(hsfe.x && hsfe.y);
    EXPECT_NEAR(hsfe.x->sigma_px, reference.x->sigma_px, 1e-3 * reference.x->sigma_px);
    EXPECT_NEAR(hsfe.y->sigma_px, reference.y->sigma_px, 1e-3 * reference.y->sigma_px);
    // The tolerance is what decides: below the rotation's 0.017 px/px it is refused.
    HsfeOptions strict;
    strict.max_motion_error_px_per_px = 0.01;
    expectThrowsMentioning([&] { analyseHsfe(seen, kScale, strict); }, "do not follow the commanded motion");
}

// A unit or axis mix-up between the sensor's pixels and the plan's is caught from the
// route's own geometry, whatever the offset: binned pixels, swapped axes, a mirrored axis.
TEST(Hsfe, aUnitOrAxisMixUpIsCaughtFromTheRouteGeometry)
{
    std::mt19937_64 rng(41);
    const auto routes = makeSixRoutes({}, rng);
    const struct {
        const char *what;
        std::function<Eigen::Vector2d(const Eigen::Vector2d &)> map;
    } mix_ups[] = {
        {"2 x 2 binned pixels", [](const Eigen::Vector2d &p) { return Eigen::Vector2d(p / 2.0); }},
        {"x and y swapped", [](const Eigen::Vector2d &p) { return Eigen::Vector2d(p.y(), p.x()); }},
        {"x mirrored", [](const Eigen::Vector2d &p) { return Eigen::Vector2d(2047.0 - p.x(), p.y()); }},
        {"y mirrored", [](const Eigen::Vector2d &p) { return Eigen::Vector2d(p.x(), 2047.0 - p.y()); }},
        {"1.1 px per px", [](const Eigen::Vector2d &p) { return Eigen::Vector2d(1023.5 + 1.1 * (p.x() - 1023.5), p.y()); }},
    };
    for (const auto &mix_up : mix_ups) {
        SCOPED_TRACE(mix_up.what);
        expectThrowsMentioning([&] { analyseHsfe(mapped(routes, mix_up.map), kScale); },
                               "do not follow the commanded motion");
    }
    HsfeOptions bad;
    bad.max_motion_error_px_per_px = 0.0;
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale, bad); }, "max_motion_error_px_per_px");
}

TEST(Hsfe, rejectsStepsThatDoNotSampleTheSubPixelPhase)
{
    std::mt19937_64 rng(39);
    SyntheticRouteSpec spec;
    spec.step_px = 1.0;
    spec.steps = 60;
    const auto routes = makeSixRoutes(spec, rng);
    expectThrowsMentioning([&] { analyseHsfe(routes, kScale); }, "sub-pixel phase");
}

} // namespace
} // namespace starbench
