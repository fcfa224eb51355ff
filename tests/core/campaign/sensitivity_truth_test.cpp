// Truth recovery of the sensitivity procedure on the simulated bench (virtual clock).
//
// The bench: the ideal sensor with shot noise, 5 e- read noise and 200 e-/s of background
// per pixel; a magnitude-6 star gives 83 333 photons/s, so over the 100 ms exposure at a
// quantum efficiency of 0.6, N(m) = 5000 * 10^(-0.4 (m - 6)) electrons.
//
// The injected detector's limiting magnitude, derived here from those parameters and the
// detector's rule, without the simulator's renderer or the bench's spot code:
//   - the spot is a Gaussian of sigma 0.8 px integrated over each pixel: pixel (i, j)
//     holds N f_i f_j, f_i = Phi((i + 1/2 - x) / sigma) - Phi((i - 1/2 - x) / sigma);
//   - each pixel adds the background b = 20 e- and normal noise of variance
//     N f_i f_j + b + r^2 (shot noise of star and background, read noise), rounded to
//     whole ADU at a gain of 1 e-/ADU, so the noise without the star is
//     s = sqrt(b + r^2 + 1/12) = 6.72 e-;
//   - the detector (the window's thresholded spot, docs/SPOTS.md) finds a star when the
//     brightest pixel of the 15 x 15 window exceeds b + 3 s, and the 8-connected pixels
//     above that level around it have an SNR E / sqrt(n s^2 + E) of at least 5 (E their
//     signal above b, n their count);
// so the detection probability at magnitude m is the share of windows drawn from that
// model in which the rule finds the star, at the plan's three positions (their sub-pixel
// phases). Drawn 4000 times per position every 0.05 mag, its first fall below 0.9 is the
// injected limiting magnitude (about 9.6 here). The bench's figure must be within
// 0.2 mag of it.
//
// NEA against the bound: with the Gaussian-fit estimator (efficient, docs/SPOTS.md), at
// every magnitude where the star was found in every capture, the pooled spread of the
// centroids is within 10 % of the Cramer-Rao bound the analysis puts beside it (from the
// stated PSF and pixel noise, the flux scaled from the brightest rung). 3 x 300 captures
// per magnitude estimate a spread to 2.4 % (1 sigma), so 10 % is four of its sigmas.
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/run_preparation.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

namespace starbench {
namespace {

namespace fs = std::filesystem;

constexpr double kPsfSigmaPx = 0.8;
constexpr double kBackgroundE = 20.0;  // 200 e-/s over 100 ms
constexpr double kReadNoiseE = 5.0;
constexpr int kWindowPx = 15;

hal::sim::SimConfig sensitivityBench()
{
    hal::sim::SimConfig c = hal::sim::idealConfig();
    c.detector.shot_noise = true;
    c.detector.read_noise_e = kReadNoiseE;
    c.detector.background_e_per_s = kBackgroundE / 0.1;
    c.spot.psf_sigma_x_px = kPsfSigmaPx;
    c.spot.psf_sigma_y_px = kPsfSigmaPx;
    c.exposure_ms = 100.0;
    return c;
}

double electronsAt(const hal::sim::SimConfig &c, double magnitude)
{
    return c.spot.mag6_photon_rate_per_s * std::pow(10.0, -0.4 * (magnitude - 6.0)) * c.exposure_ms / 1000.0
           * c.detector.quantum_efficiency;
}

double phi(double z)
{
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// The derivation's detection probability at `electrons` for a star `dx`, `dy` px from the
// window's centre pixel.
double modelDetection(double electrons, double dx, double dy, int draws, std::mt19937_64 &engine)
{
    const int half = kWindowPx / 2;
    std::vector<double> f(kWindowPx);
    std::vector<double> g(kWindowPx);
    for (int i = 0; i < kWindowPx; ++i) {
        const double u = i - half;
        f[i] = phi((u + 0.5 - dx) / kPsfSigmaPx) - phi((u - 0.5 - dx) / kPsfSigmaPx);
        g[i] = phi((u + 0.5 - dy) / kPsfSigmaPx) - phi((u - 0.5 - dy) / kPsfSigmaPx);
    }
    const double s2 = kBackgroundE + kReadNoiseE * kReadNoiseE + 1.0 / 12.0;
    const double threshold = 3.0 * std::sqrt(s2);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::vector<double> signal(kWindowPx * kWindowPx);
    int detected = 0;
    for (int d = 0; d < draws; ++d) {
        int peak = 0;
        for (int r = 0; r < kWindowPx; ++r)
            for (int c = 0; c < kWindowPx; ++c) {
                const double mean = electrons * f[c] * g[r];
                const double value = std::round(mean + kBackgroundE
                                                + std::sqrt(mean + kBackgroundE + kReadNoiseE * kReadNoiseE) * unit(engine));
                signal[r * kWindowPx + c] = value - kBackgroundE;
                if (signal[r * kWindowPx + c] > signal[peak])
                    peak = r * kWindowPx + c;
            }
        if (!(signal[peak] > threshold))
            continue;
        std::vector<int> queue{peak};
        std::vector<char> seen(signal.size(), 0);
        seen[peak] = 1;
        double energy = 0.0;
        for (std::size_t next = 0; next < queue.size(); ++next) {
            const int p = queue[next];
            energy += signal[p];
            const int r = p / kWindowPx, c = p % kWindowPx;
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    if (rr < 0 || cc < 0 || rr >= kWindowPx || cc >= kWindowPx)
                        continue;
                    const int q = rr * kWindowPx + cc;
                    if (!seen[q] && signal[q] > threshold) {
                        seen[q] = 1;
                        queue.push_back(q);
                    }
                }
        }
        const double n = static_cast<double>(queue.size());
        if (energy / std::sqrt(n * s2 + energy) >= 5.0)
            ++detected;
    }
    return static_cast<double>(detected) / draws;
}

// The first fall of the model's detection below `level`, interpolated on a 0.05 mag grid.
double injectedLimitingMagnitude(const hal::sim::SimConfig &c, const Plan &plan, double level)
{
    std::vector<std::pair<double, double>> phases;
    for (const PlanStep &step : plan.steps) {
        const std::pair<double, double> phase{step.expected_x_px - std::round(step.expected_x_px),
                                              step.expected_y_px - std::round(step.expected_y_px)};
        if (std::find(phases.begin(), phases.end(), phase) == phases.end())
            phases.push_back(phase);
    }
    std::mt19937_64 engine(11);
    double previous_m = 0.0, previous_p = 1.0;
    for (double m = 8.0; m < 13.0; m += 0.05) {
        double p = 0.0;
        for (const auto &[dx, dy] : phases)
            p += modelDetection(electronsAt(c, m), dx, dy, 4000, engine) / static_cast<double>(phases.size());
        if (p < level)
            return previous_m + (previous_p - level) / (previous_p - p) * (m - previous_m);
        previous_m = m;
        previous_p = p;
    }
    return NAN;
}

class SensitivityTruth : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-sensitivity-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(SensitivityTruth, theLimitingMagnitudeAndTheNeaAgainstItsBoundAreRecovered)
{
    const hal::sim::SimConfig config = sensitivityBench();
    hal::Bench bench = hal::sim::makeSimulatedBench(config);
    PlanParameters p;
    p.procedure = Procedure::Sensitivity;
    p.sensitivity = {6.0, 11.5, 0.25, 3, 0.6, 300};
    const Plan plan = buildPlan(p, planInstrumentOf(bench));
    ASSERT_TRUE(dryRun(plan).ok);
    RunOptions options;
    options.estimator = CentroidEstimator::GaussianFit;
    SessionHeader header;
    header.procedure = "sensitivity";
    header.plan_json = planToJson(plan);
    header.bench_json = "{}";
    header.run_options_json = runOptionsToJson(options);
    std::unique_ptr<Session> session = makeSqliteSessionStorage()->create((dir_ / "s.starbench").string(), header);
    Runner runner(plan, prepareRunDevices(bench, plan), *session, options);
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_skipped, 0) << "a star too faint to see is a non-detection, not a failed step";
    session->close();

    AnalysisOptions analysis;
    applyAnalysisOption(analysis, "sensitivity.psf_sigma_px=0.8");
    applyAnalysisOption(analysis, "sensitivity.pixel_noise_e=" + std::to_string(std::sqrt(kBackgroundE + kReadNoiseE * kReadNoiseE)));
    const CampaignResult result = analyseSession(*session, analysis);
    ASSERT_TRUE(result.sensitivity) << (result.not_analysed.empty() ? "" : result.not_analysed.front().reason);
    const SensitivityResult &s = *result.sensitivity;
    ASSERT_EQ(s.magnitudes.size(), 23u);
    EXPECT_EQ(s.positions, 3);
    EXPECT_EQ(s.magnitudes.front().detection_probability, 1.0);
    EXPECT_LT(s.magnitudes.back().detection_probability, 0.1) << "the faintest rung is lost in the noise";

    const double injected = injectedLimitingMagnitude(config, plan, 0.9);
    ASSERT_TRUE(s.limiting_magnitude) << s.limiting_note;
    EXPECT_NEAR(*s.limiting_magnitude, injected, 0.2) << "injected " << injected;
    std::printf("limiting magnitude %.3f, injected %.3f (%s)\n", *s.limiting_magnitude, injected,
                s.limiting_note.c_str());
    RecordProperty("limiting_magnitude", std::to_string(*s.limiting_magnitude));
    RecordProperty("injected_limiting_magnitude", std::to_string(injected));

    // The flux the bound scales from is the simulator's, to the Gaussian fit's few-per-mille bias.
    EXPECT_NEAR(s.reference_electrons / electronsAt(config, s.reference_magnitude), 1.0, 0.02);
    int compared = 0;
    for (const SensitivityAtMagnitude &m : s.magnitudes) {
        if (m.detected < m.trials)
            continue;
        ++compared;
        EXPECT_NEAR(m.nea_x_px / m.bound_x_px, 1.0, 0.10) << "magnitude " << m.magnitude;
        EXPECT_NEAR(m.nea_y_px / m.bound_y_px, 1.0, 0.10) << "magnitude " << m.magnitude;
        std::printf("m %.2f  P %.3f [%.3f, %.3f]  NEA %.4f %.4f px  bound %.4f %.4f px\n", m.magnitude,
                    m.detection_probability, m.interval.lower, m.interval.upper, m.nea_x_px, m.nea_y_px, m.bound_x_px,
                    m.bound_y_px);
    }
    EXPECT_GE(compared, 10);
}

} // namespace
} // namespace starbench
