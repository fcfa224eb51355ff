// The simulated sensor on a turning table: the spot smeared along its path over the
// exposure (its length, its peak, its flux) and the sensor's time-tag latency.
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_devices.h"
#include "hal/sim/sim_profile.h"
#include "hal/sim/sim_world.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace starbench::hal::sim {
namespace {

constexpr double kExposureS = 0.1;
constexpr double kSigmaPx = 0.8;

// The noise-free sensor with one bright star and a table that reaches its rate quickly.
SimConfig smearConfig()
{
    SimConfig c = idealConfig();
    c.exposure_ms = kExposureS * 1000.0;
    c.spot.psf_sigma_x_px = kSigmaPx;
    c.spot.psf_sigma_y_px = kSigmaPx;
    c.star_magnitude = 3.0;
    c.turntable.acceleration_deg_s2 = 100.0;
    return c;
}

// The integral of the standard normal CDF: d/dz [z Phi(z) + phi(z)] = Phi(z).
double integralOfPhi(double z)
{
    const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    return z * 0.5 * std::erfc(-z / std::sqrt(2.0)) + phi;
}

// The share of a Gaussian spot (width sigma) whose centre runs uniformly from `from` to
// `to` that falls on pixel `pixel` (1-D, exact): the mean over the path of the pixel's
// fraction, from the antiderivative above, written here apart from the renderer.
double smearedFraction(int pixel, double from, double to, double sigma)
{
    const double hi = pixel + 0.5;
    const double lo = pixel - 0.5;
    if (std::abs(to - from) < 1e-12)
        return 0.5 * (std::erf((hi - from) / (std::sqrt(2.0) * sigma)) - std::erf((lo - from) / (std::sqrt(2.0) * sigma)));
    // d/du Phi((hi - u) / sigma) integrates to -sigma * I((hi - u) / sigma).
    auto piece = [&](double edge) {
        return -sigma * (integralOfPhi((edge - to) / sigma) - integralOfPhi((edge - from) / sigma));
    };
    return (piece(hi) - piece(lo)) / (to - from);
}

struct Capture {
    Frame frame;
    double started_s = 0.0;
};

// A window around the star after the table has turned about rotation at `rate_deg_s`
// for a while (constant speed through the exposure), or at rest for rate 0.
Capture captureAtRate(const SimConfig &config, double rate_deg_s, int window_px = 81)
{
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(config, world);
    if (rate_deg_s > 0.0) {
        bench.turntable->setMotionProfile(rate_deg_s, config.turntable.acceleration_deg_s2);
        bench.turntable->moveTo({-2.0, 0.0});
        EXPECT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(600)));
        bench.turntable->moveTo({2.0, 0.0});
        // Past the ramp (rate / acceleration), so the table holds the rate; the star then
        // crosses the centre of the detector during the exposure.
        const double ramp_s = rate_deg_s / config.turntable.acceleration_deg_s2;
        const double to_centre_s = ramp_s / 2.0 + 2.0 / rate_deg_s - kExposureS / 2.0;
        bench.clock->sleepFor(to_centre_s);
    }
    const std::optional<Eigen::Vector2d> centre = world->geometry().pixelForTableAngles({Angle::degrees(0.0), Angle::degrees(0.0)});
    const int x0 = static_cast<int>(std::lround(centre->x())) - window_px / 2;
    const int y0 = static_cast<int>(std::lround(centre->y())) - window_px / 2;
    Capture c;
    c.started_s = bench.clock->nowS();
    c.frame = bench.star_sensor->captureWindow({x0, y0, window_px, window_px});
    return c;
}

double signalSum(const Frame &f, double bias_adu)
{
    double sum = 0.0;
    for (std::uint16_t v : f.pixels)
        sum += v - bias_adu;
    return sum;
}

// The smear's length in pixels: the focal length in pixels times the angle turned.
double expectedSmearPx(const SimConfig &c, double rate_deg_s)
{
    const double focal_px = 0.5 * c.optics.width_px / std::tan(0.5 * c.optics.field_of_view_deg * std::numbers::pi / 180.0);
    return focal_px * rate_deg_s * kExposureS * std::numbers::pi / 180.0;
}

TEST(SimRate, smearRunsRateTimesExposureAlongThePath)
{
    const SimConfig c = smearConfig();
    for (double rate : {0.5, 1.0, 2.0}) {
        const Capture moving = captureAtRate(c, rate);
        const Frame &f = moving.frame;
        // Second moments about the centroid: a uniform path of length L adds L^2 / 12 to
        // the spot's variance along it and nothing across.
        double sum = 0.0, mx = 0.0, my = 0.0;
        for (int r = 0; r < f.region.height; ++r)
            for (int col = 0; col < f.region.width; ++col) {
                const double v = f.pixels[static_cast<std::size_t>(r * f.region.width + col)] - c.detector.bias_adu;
                sum += v;
                mx += v * col;
                my += v * r;
            }
        mx /= sum;
        my /= sum;
        double vx = 0.0, vy = 0.0;
        for (int r = 0; r < f.region.height; ++r)
            for (int col = 0; col < f.region.width; ++col) {
                const double v = f.pixels[static_cast<std::size_t>(r * f.region.width + col)] - c.detector.bias_adu;
                vx += v * (col - mx) * (col - mx);
                vy += v * (r - my) * (r - my);
            }
        vx /= sum;
        vy /= sum;
        const double length_px = std::sqrt(12.0 * (vx - vy));
        EXPECT_NEAR(length_px, expectedSmearPx(c, rate), 0.02 * expectedSmearPx(c, rate)) << "rate " << rate;
        // The path's middle is the spot's centre at mid-exposure (the truth).
        ASSERT_TRUE(f.truth.has_value());
        EXPECT_NEAR(f.region.x + mx, f.truth->star_x_px, 0.02) << "rate " << rate;
        EXPECT_NEAR(f.region.y + my, f.truth->star_y_px, 0.02) << "rate " << rate;
    }
}

TEST(SimRate, peakFallsAsTheSmearModelSaysAndFluxIsConserved)
{
    const SimConfig c = smearConfig();
    const Capture rest = captureAtRate(c, 0.0);
    const double rest_flux = signalSum(rest.frame, c.detector.bias_adu);
    // The photometric model: photons x QE, one pixel per electron at gain 1.
    const double photons = c.spot.mag6_photon_rate_per_s * std::pow(10.0, -0.4 * (c.star_magnitude - 6.0)) * kExposureS;
    EXPECT_NEAR(rest_flux, photons * c.detector.quantum_efficiency, 0.002 * rest_flux);
    for (double rate : {0.2, 1.0, 3.0}) {
        const Capture moving = captureAtRate(c, rate);
        const Frame &f = moving.frame;
        ASSERT_TRUE(f.truth.has_value());
        EXPECT_NEAR(signalSum(f, c.detector.bias_adu), rest_flux, 0.002 * rest_flux) << "rate " << rate;
        // Every pixel against the path integral: the spot's centre from truth, the path
        // along detector x (rotation turns the star along the rows at the field centre).
        const double half = 0.5 * expectedSmearPx(c, rate);
        const double electrons = photons * c.detector.quantum_efficiency;
        double worst = 0.0, model_peak = 0.0, peak = 0.0;
        for (int r = 0; r < f.region.height; ++r)
            for (int col = 0; col < f.region.width; ++col) {
                const int px = f.region.x + col;
                const int py = f.region.y + r;
                const double model = electrons
                                     * smearedFraction(px, f.truth->star_x_px - half, f.truth->star_x_px + half, kSigmaPx)
                                     * smearedFraction(py, f.truth->star_y_px, f.truth->star_y_px, kSigmaPx);
                const double got = f.pixels[static_cast<std::size_t>(r * f.region.width + col)] - c.detector.bias_adu;
                worst = std::max(worst, std::abs(got - model));
                model_peak = std::max(model_peak, model);
                peak = std::max(peak, got);
            }
        // The pixel values are rounded to whole ADU, and the path is straight to well
        // under a hundredth of a pixel over it.
        EXPECT_LT(worst, 0.01 * model_peak + 1.0) << "rate " << rate;
        EXPECT_NEAR(peak, model_peak, 0.01 * model_peak + 1.0) << "rate " << rate;
    }
}

TEST(SimRate, timeTagsAreLateByTheLatency)
{
    SimConfig c = smearConfig();
    const Capture on_time = captureAtRate(c, 1.0, 21);
    EXPECT_NEAR(on_time.frame.timestamp_s, on_time.started_s + 0.5 * kExposureS, 1e-12);
    c.timing.time_tag_latency_ms = 7.5;
    const Capture late = captureAtRate(c, 1.0, 21);
    EXPECT_NEAR(late.frame.timestamp_s - (late.started_s + 0.5 * kExposureS), 0.0075, 1e-12);
    // The exposure itself is the same: same table, same star, only the tag moves.
    ASSERT_TRUE(late.frame.truth && on_time.frame.truth);
    EXPECT_DOUBLE_EQ(late.frame.truth->star_x_px, on_time.frame.truth->star_x_px);
    EXPECT_DOUBLE_EQ(late.frame.truth->table_rotation_deg, on_time.frame.truth->table_rotation_deg);

    // The attitude stream's tags too.
    SimConfig pattern = idealConfig();
    pattern.timing.time_tag_latency_ms = -3.0;
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(pattern, world);
    bench.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    const double before_s = bench.clock->nowS();
    const AttitudeSample sample = bench.star_sensor->nextAttitude();
    EXPECT_NEAR(sample.timestamp_s, before_s + 0.5 * pattern.exposure_ms / 1000.0 - 0.003, 1e-12);
    EXPECT_TRUE(sample.valid);
}

TEST(SimRate, latencyIsAProfileKeyWithItsRange)
{
    SimConfig c;
    applyOverride(c, "timing.time_tag_latency_ms=12.5");
    EXPECT_DOUBLE_EQ(c.timing.time_tag_latency_ms, 12.5);
    EXPECT_THROW(applyOverride(c, "timing.time_tag_latency_ms=5000"), OverrideError);
    bool listed = false;
    for (const ProfileKey &key : profileKeys())
        listed = listed || key.key == "timing.time_tag_latency_ms";
    EXPECT_TRUE(listed);
}

} // namespace
} // namespace starbench::hal::sim
