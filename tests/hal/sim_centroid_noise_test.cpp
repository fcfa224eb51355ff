// The simulated detector's centroid noise is the one shot and read noise allow: on a
// bench with shot and read noise only (no fixed pattern, hot pixels, background, dark
// signal, table jitter or wander), the spread of the Gaussian-fit centroid of a star
// captured again and again at one position matches the Cramer-Rao bound, at two
// brightness levels, and falls as 1 / sqrt(N) between them.
//
// Tolerance: 400 captures estimate a standard deviation to 1 / sqrt(2 * 399) = 3.5 %
// (1 sigma); the Gaussian fit (five parameters, weights from its own model) is efficient
// at these fluxes (over twelve seeds its spread is 0.92 .. 1.08 of the bound). 15 % is
// four sigma of the sampling error: a renderer whose noise variance were off by a third
// fails. The ratio of two spreads has about 5 % sampling error, so it gets 15 % too.
#include "core/spots/centroid_estimators.h"
#include "core/spots/cramer_rao.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_devices.h"
#include "hal/sim/sim_world.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace starbench::hal::sim {
namespace {

constexpr int kCaptures = 400;
constexpr int kWindowPx = 15;
constexpr double kReadNoiseE = 5.0;
constexpr double kTolerance = 0.15;

struct CentroidNoise {
    double electrons = 0.0;  // in the whole spot
    double sigma_x_px = 0.0;
    double sigma_y_px = 0.0;
    CentroidBound bound{};
};

double standardDeviation(const std::vector<double> &v)
{
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= static_cast<double>(v.size());
    double sum_sq = 0.0;
    for (double x : v)
        sum_sq += (x - mean) * (x - mean);
    return std::sqrt(sum_sq / static_cast<double>(v.size() - 1));
}

CentroidNoise centroidNoiseAt(double magnitude)
{
    SimConfig c = idealConfig();
    c.detector.shot_noise = true;
    c.detector.read_noise_e = kReadNoiseE;
    c.star_magnitude = magnitude;
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(c, world);
    // A sub-pixel phase of about (0.3, 0.7): neither a pixel centre nor a corner.
    const double f_px = world->camera().focalLengthPx();
    const double deg_per_rad = 180.0 / std::numbers::pi;
    bench.turntable->moveTo({std::atan(0.8 / f_px) * deg_per_rad, std::atan(0.2 / f_px) * deg_per_rad});
    EXPECT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(5)));

    auto &sensor = dynamic_cast<SimStarSensor &>(*bench.star_sensor);
    sensor.captureWindow({0, 0, 8, 8});
    const double x_true = sensor.lastTruth().star_x_px;
    const double y_true = sensor.lastTruth().star_y_px;
    const int half = kWindowPx / 2;
    const PixelWindow window{static_cast<int>(std::lround(x_true)) - half, static_cast<int>(std::lround(y_true)) - half,
                             kWindowPx, kWindowPx};
    EstimatorOptions options;
    options.gain_e_per_adu = c.detector.gain_e_per_adu;
    options.saturation_adu = sensor.info().saturation_adu;

    std::vector<double> xs;
    std::vector<double> ys;
    for (int i = 0; i < kCaptures; ++i) {
        const Frame frame = sensor.captureWindow(window);
        const ImageView16 view{frame.pixels.data(), window.width, window.height, window.width, window.x, window.y};
        const auto spot = centroidWindow(view, CentroidEstimator::GaussianFit, options);
        EXPECT_TRUE(spot);
        if (!spot)
            continue;
        EXPECT_FALSE(spot->saturated);
        xs.push_back(spot->x_px);
        ys.push_back(spot->y_px);
    }
    CentroidNoise noise;
    noise.electrons = c.spot.mag6_photon_rate_per_s * std::pow(10.0, -0.4 * (magnitude - 6.0))
                      * (c.exposure_ms / 1000.0) * c.detector.quantum_efficiency;
    noise.sigma_x_px = standardDeviation(xs);
    noise.sigma_y_px = standardDeviation(ys);
    const PsfModel psf{c.spot.psf_sigma_x_px, noise.electrons, 0.0, kReadNoiseE, c.detector.gain_e_per_adu};
    noise.bound = centroidCramerRaoBound(psf, x_true, y_true, kWindowPx);
    return noise;
}

TEST(SimCentroidNoise, gaussianFitSpreadMatchesTheCramerRaoBoundAndFallsAsOneOverRootN)
{
    const CentroidNoise faint = centroidNoiseAt(5.0);   // 12 600 e-
    const CentroidNoise bright = centroidNoiseAt(3.5);  // 50 000 e-, 3.98 times as many
    for (const CentroidNoise *n : {&faint, &bright}) {
        const double ratio_x = n->sigma_x_px / n->bound.sigma_x_px;
        const double ratio_y = n->sigma_y_px / n->bound.sigma_y_px;
        EXPECT_NEAR(ratio_x, 1.0, kTolerance) << n->electrons << " e-: sigma_x " << n->sigma_x_px << " px, bound "
                                              << n->bound.sigma_x_px << " px";
        EXPECT_NEAR(ratio_y, 1.0, kTolerance) << n->electrons << " e-: sigma_y " << n->sigma_y_px << " px, bound "
                                              << n->bound.sigma_y_px << " px";
        RecordProperty("measured_over_bound_x_" + std::to_string(static_cast<int>(n->electrons)), std::to_string(ratio_x));
        RecordProperty("measured_over_bound_y_" + std::to_string(static_cast<int>(n->electrons)), std::to_string(ratio_y));
    }
    // Shot-noise limited: four times the electrons, half the spread (read noise adds 4 %
    // to the faint star's, which the bound's own ratio shows).
    const double root_n_ratio = std::sqrt(bright.electrons / faint.electrons);
    const double measured_ratio = 0.5 * (faint.sigma_x_px / bright.sigma_x_px + faint.sigma_y_px / bright.sigma_y_px);
    const double bound_ratio = faint.bound.sigma_x_px / bright.bound.sigma_x_px;
    EXPECT_NEAR(bound_ratio / root_n_ratio, 1.0, 0.05) << "bound ratio " << bound_ratio;
    EXPECT_NEAR(measured_ratio / root_n_ratio, 1.0, kTolerance)
        << "measured ratio " << measured_ratio << ", sqrt(N2 / N1) " << root_n_ratio;
    RecordProperty("faint_over_bright_measured", std::to_string(measured_ratio));
    RecordProperty("faint_over_bright_root_n", std::to_string(root_n_ratio));
}

} // namespace
} // namespace starbench::hal::sim
