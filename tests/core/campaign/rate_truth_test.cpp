// Truth recovery of the rate procedure on the simulated bench (virtual clock).
//
// The bench: the ideal sensor with shot noise, 5 e- read noise and 200 e-/s of background
// per pixel, a magnitude-4 star (83 333 x 10^0.8 photons/s over the 100 ms exposure at a
// quantum efficiency of 0.6: N = 31 548 e-), Gaussian PSF of sigma 0.8 px, and time tags
// 8 ms late (timing.time_tag_latency_ms). The table turns about azimuth and tilt at four
// rates, 400 samples each.
//
// The lag: the readback at a tag 8 ms late is where the table was 8 ms after the
// exposure, so the error along the star's motion is -rate x 8 ms; the fitted lag must be
// within 5 % or 0.1 ms of 8 ms.
//
// The noise against the smear model, derived here from the photometric model and the
// estimator's rule, without the simulator's renderer: during the exposure the spot's
// centre runs uniformly over L = f * rate * T pixels (f the focal length in pixels), so
// pixel i along the motion holds mu_i = N * the mean over the path of its Gaussian share
// (the exact antiderivative of Phi, below) times, across it, the Gaussian share itself.
// The thresholded centre of gravity (docs/SPOTS.md) sums the signal of the pixels above
// background + 3 s (s^2 = b + r^2 + 1/12, the rounding), connected to the spot. Which
// pixels those are is itself random: a pixel of mean mu_i and variance v_i = mu_i + s^2
// adds w_i = I_i 1{I_i > T}, whose mean and variance are the truncated normal's,
//   E w = mu Q + sd p(a),  E w^2 = (mu^2 + v) Q + sd p(a) (mu + T),
// a = (T - mu) / sd, Q = 1 - Phi(a), p the normal density; far above the threshold they
// are mu and v, far below 0. To first order the centroid's variance along an axis is
// sum_i (u_i - u_c)^2 var(w_i) / (sum_i E w_i)^2, over the pixels above the threshold on
// average and the ring of pixels touching them (a pixel further out joins only through a
// ring pixel that did, rarely). 3 x that sigma, per rate and axis, is the model's noise.
// The random pixels matter across the motion: there the spot keeps its width, and once
// the smear has spread the flux so that a whole row of pixels beside the track sits near
// the threshold (L about 10 px here: the track, through the field's centre 1023.5, runs
// on a pixel edge, and those rows lie 2.5 px from it), their coming and going moves the
// centroid across by up to 40 % more than a fixed set of pixels would; a track on a pixel
// centre has its rows at 2 px, near the threshold at L about 40 px. Along the motion the
// smear dominates (the noise grows as L / sqrt(12 N) once L is a few pixels). The bench's
// 3 sigma about the fitted motion must be within 15 % of the model along and across the
// motion: 400 samples estimate a sigma to 3.6 %, 1 sigma, and the model leaves out the
// border's estimate of the background and noise (a few percent) and, along the motion,
// the lag's curve in pixels (the lag spans more pixels off axis, as sec^2 of the field
// angle: 2 % of the noise at 4 deg/s).
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/run_preparation.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kPsfSigmaPx = 0.8;
constexpr double kBackgroundE = 20.0;  // 200 e-/s over 100 ms
constexpr double kReadNoiseE = 5.0;
constexpr double kExposureS = 0.1;
constexpr double kLatencyMs = 8.0;
constexpr double kMagnitude = 4.0;
constexpr int kSamples = 400;  // per rate and axis

hal::sim::SimConfig rateBench()
{
    hal::sim::SimConfig c = hal::sim::idealConfig();
    c.detector.shot_noise = true;
    c.detector.read_noise_e = kReadNoiseE;
    c.detector.background_e_per_s = kBackgroundE / kExposureS;
    c.spot.psf_sigma_x_px = kPsfSigmaPx;
    c.spot.psf_sigma_y_px = kPsfSigmaPx;
    c.exposure_ms = kExposureS * 1000.0;
    c.star_magnitude = kMagnitude;
    c.timing.time_tag_latency_ms = kLatencyMs;
    return c;
}

double normalCdf(double z)
{
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double normalDensity(double z)
{
    return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}

// d/dz [z Phi(z) + p(z)] = Phi(z).
double integralOfPhi(double z)
{
    return z * normalCdf(z) + normalDensity(z);
}

// Pixel i's share of a Gaussian whose centre runs uniformly over [c - L/2, c + L/2]
// (L = 0: at rest at c).
double share(int i, double centre_px, double length_px)
{
    const double s = kPsfSigmaPx;
    if (length_px <= 0.0)
        return normalCdf((i + 0.5 - centre_px) / s) - normalCdf((i - 0.5 - centre_px) / s);
    const double a = centre_px - 0.5 * length_px, b = centre_px + 0.5 * length_px;
    const auto piece = [&](double edge) { return -s * (integralOfPhi((edge - b) / s) - integralOfPhi((edge - a) / s)); };
    return (piece(i + 0.5) - piece(i - 0.5)) / length_px;
}

// What a pixel of mean mu adds to the thresholded sums: I 1{I > T}, I ~ N(mu, mu + s^2).
struct IncludedSignal {
    double mean = 0.0;
    double variance = 0.0;
};

IncludedSignal includedSignal(double mu, double s2, double threshold)
{
    const double sd = std::sqrt(mu + s2);
    const double a = (threshold - mu) / sd;
    const double q = 1.0 - normalCdf(a);
    const double p = normalDensity(a);
    const double mean = mu * q + sd * p;
    const double second = (mu * mu + mu + s2) * q + sd * p * (mu + threshold);
    return {mean, std::max(0.0, second - mean * mean)};
}

struct ModelNoise {
    double along_px = 0.0;
    double across_px = 0.0;
};

// The thresholded centre of gravity's 1 sigma along and across the motion (see the top),
// the path crossing at `across_phase_px` from a pixel centre; the variance is averaged
// over the path's phase along the motion (each capture's is another).
ModelNoise modelNoise(double electrons, double length_px, double across_phase_px)
{
    const double s2 = kBackgroundE + kReadNoiseE * kReadNoiseE + 1.0 / 12.0;
    const double threshold = 3.0 * std::sqrt(s2);
    const int half_along = static_cast<int>(std::ceil(0.5 * length_px + 6.0 * kPsfSigmaPx)) + 1;
    const int half_across = static_cast<int>(std::ceil(6.0 * kPsfSigmaPx)) + 1;
    const int columns = 2 * half_across + 1;
    const auto index = [&](int i, int j) {
        return static_cast<std::size_t>((i + half_along) * columns + (j + half_across));
    };
    constexpr int kPhases = 8;
    double along2 = 0.0, across2 = 0.0;
    for (int k = 0; k < kPhases; ++k) {
        const double along_phase = static_cast<double>(k) / kPhases;
        std::vector<double> mu(static_cast<std::size_t>((2 * half_along + 1) * columns));
        for (int i = -half_along; i <= half_along; ++i)
            for (int j = -half_across; j <= half_across; ++j)
                mu[index(i, j)] =
                    electrons * share(i, along_phase, length_px) * share(j, across_phase_px, 0.0);
        // Above the threshold on average, or touching such a pixel (8-connected).
        const auto counted = [&](int i, int j) {
            for (int di = -1; di <= 1; ++di)
                for (int dj = -1; dj <= 1; ++dj)
                    if (std::abs(i + di) <= half_along && std::abs(j + dj) <= half_across
                        && mu[index(i + di, j + dj)] > threshold)
                        return true;
            return false;
        };
        std::vector<IncludedSignal> pixels(mu.size());
        double energy = 0.0, moment_along = 0.0, moment_across = 0.0;
        for (int i = -half_along; i <= half_along; ++i)
            for (int j = -half_across; j <= half_across; ++j) {
                if (!counted(i, j))
                    continue;
                const IncludedSignal w = includedSignal(mu[index(i, j)], s2, threshold);
                pixels[index(i, j)] = w;
                energy += w.mean;
                moment_along += w.mean * i;
                moment_across += w.mean * j;
            }
        const double centre_along = moment_along / energy, centre_across = moment_across / energy;
        double var_along = 0.0, var_across = 0.0;
        for (int i = -half_along; i <= half_along; ++i)
            for (int j = -half_across; j <= half_across; ++j) {
                const double v = pixels[index(i, j)].variance;
                var_along += (i - centre_along) * (i - centre_along) * v;
                var_across += (j - centre_across) * (j - centre_across) * v;
            }
        along2 += var_along / (energy * energy) / kPhases;
        across2 += var_across / (energy * energy) / kPhases;
    }
    return {std::sqrt(along2), std::sqrt(across2)};
}

class RateTruth : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-rate-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(RateTruth, theLatencyAndTheNoiseOfTheSmearedSpotAreRecovered)
{
    const hal::sim::SimConfig config = rateBench();
    hal::Bench bench = hal::sim::makeSimulatedBench(config);
    PlanParameters p;
    p.procedure = Procedure::Rate;
    p.rate.rates_deg_s = {0.2, 1.0, 2.0, 4.0};
    p.rate.axes = {RateAxis::Azimuth, RateAxis::Tilt};
    p.rate.samples = kSamples;
    const Plan plan = buildPlan(p, planInstrumentOf(bench));
    ASSERT_TRUE(dryRun(plan).ok);
    RunOptions options;
    options.estimator = CentroidEstimator::ThresholdedCog;
    SessionHeader header;
    header.procedure = "rate";
    header.plan_json = planToJson(plan);
    header.bench_json = "{}";
    header.run_options_json = runOptionsToJson(options);
    std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / "s.starbench").string(), header);
    Runner runner(plan, prepareRunDevices(bench, plan), *session, options);
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_skipped, 0);
    session->close();

    const CampaignResult result = analyseSession(*session, AnalysisOptions{});
    ASSERT_TRUE(result.rate) << (result.not_analysed.empty() ? "" : result.not_analysed.front().reason);
    const RateResult &r = *result.rate;
    std::printf("lag %.4f ms [%.4f, %.4f], injected %.1f ms\n", r.lag_ms, r.lag_interval_ms.lower,
                r.lag_interval_ms.upper, kLatencyMs);
    EXPECT_NEAR(r.lag_ms, kLatencyMs, std::max(0.05 * kLatencyMs, 0.1));
    EXPECT_LT(r.lag_interval_ms.lower, r.lag_ms);
    EXPECT_GT(r.lag_interval_ms.upper, r.lag_ms);
    RecordProperty("lag_ms", std::to_string(r.lag_ms));

    const double electrons = config.spot.mag6_photon_rate_per_s * std::pow(10.0, -0.4 * (kMagnitude - 6.0)) * kExposureS
                             * config.detector.quantum_efficiency;
    const double focal_px = 0.5 * config.optics.width_px / std::tan(0.5 * config.optics.field_of_view_deg * std::numbers::pi / 180.0);
    const double pixel_arcsec = result.pixel_angle_arcsec;
    ASSERT_EQ(r.rates.size(), 8u);
    for (const RateAtAxis &at : r.rates) {
        EXPECT_EQ(at.samples, kSamples);
        EXPECT_EQ(at.valid, kSamples) << at.axis << " " << at.rate_deg_s
                                      << ": a bright star is tracked at every rate";
        // The mean error along the motion is the lag at this rate.
        const double star_arcsec_s = at.rate_deg_s * 3600.0;
        EXPECT_NEAR(at.mean_lag_arcsec, star_arcsec_s * kLatencyMs / 1000.0, 0.05 * star_arcsec_s * kLatencyMs / 1000.0 + 0.05);
        const double length_px = focal_px * at.rate_deg_s * std::numbers::pi / 180.0 * kExposureS;
        // The sweep crosses the field's centre, 1023.5: half a pixel from a pixel's centre.
        const ModelNoise model = modelNoise(electrons, length_px, 0.5);
        const bool along_x = at.axis == "azimuth";
        const double model_x = 3.0 * pixel_arcsec * (along_x ? model.along_px : model.across_px);
        const double model_y = 3.0 * pixel_arcsec * (along_x ? model.across_px : model.along_px);
        std::printf("%-8s %.1f deg/s  L %.1f px  mean lag %.2f\"  noise x %.3f\" (model %.3f)  y %.3f\" (model %.3f)\n",
                    at.axis.c_str(), at.rate_deg_s, length_px, at.mean_lag_arcsec, at.noise_x_arcsec, model_x,
                    at.noise_y_arcsec, model_y);
        const double along = along_x ? at.noise_x_arcsec : at.noise_y_arcsec;
        const double across = along_x ? at.noise_y_arcsec : at.noise_x_arcsec;
        EXPECT_NEAR(along / (along_x ? model_x : model_y), 1.0, 0.15) << at.axis << " " << at.rate_deg_s;
        EXPECT_NEAR(across / (along_x ? model_y : model_x), 1.0, 0.15) << at.axis << " " << at.rate_deg_s;
    }
    EXPECT_FALSE(r.tracking_loss_deg_s.has_value());
}

} // namespace
} // namespace starbench
