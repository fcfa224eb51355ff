#include "hal/sim/sim_world.h"

#include "core/geometry/attitude.h"
#include "core/spots/centroid_estimators.h"
#include "hal/api/device_fault.h"

#include <cmath>
#include <thread>

// The simulated sensor's attitude stream: one file of SimWorld's, kept apart from the
// frames and the table.
namespace starbench::hal::sim {

void SimWorld::setAttitudeRateHz(double rate_hz)
{
    if (!std::isfinite(rate_hz) || rate_hz < 0.01 || rate_hz > 100.0)
        throw DeviceFault("star sensor attitude rate must be in [0.01, 100] Hz, got " + std::to_string(rate_hz));
    std::lock_guard lock(mutex_);
    attitude_rate_hz_ = rate_hz;
}

double SimWorld::attitudeRateHz() const
{
    std::lock_guard lock(mutex_);
    return attitude_rate_hz_;
}

AttitudeSample SimWorld::nextAttitude(Eigen::Quaterniond *true_attitude, std::vector<std::array<double, 2>> *centroids_px,
                                      CaptureTruth *truth_out)
{
    if (centroids_px)
        centroids_px->clear();
    std::unique_lock lock(mutex_);
    const double exposure_s = exposure_ms_ / 1000.0;
    const double start_s = std::max(clock_.nowS(), last_attitude_s_ + 1.0 / attitude_rate_hz_);
    if (clock_.mode() == ClockMode::Virtual) {
        clock_.advanceTo(start_s);
    } else {
        lock.unlock();
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, start_s - nowS())));
        lock.lock();
    }
    last_attitude_s_ = start_s;
    const double mid_s = clock_.nowS() + 0.5 * exposure_s;
    countCaptureLocked(exposure_s);

    CaptureTruth truth;
    Eigen::Matrix3d attitude;
    const ExposureScene scene = sceneLocked(mid_s, truth, attitude);
    const Eigen::Quaterniond true_q(attitude);
    if (true_attitude)
        *true_attitude = true_q;
    if (truth_out)
        *truth_out = truth;
    const std::shared_ptr<const AliasTable> background = backgroundTableLocked(scene);
    std::vector<std::uint64_t> window_seeds;
    for (std::size_t i = 0; i < scene.stars.size(); ++i)
        window_seeds.push_back(rng_());
    const StarSimulatorMode mode = star_mode_;
    const std::vector<CatalogueStar> catalogue = catalogue_;
    if (clock_.mode() == ClockMode::Virtual)
        clock_.pass(exposure_s);
    lock.unlock();

    // The sensor tracks each star of the pattern in its own window, as a tracking-mode
    // sensor does once it has identified them.
    AttitudeSample sample;
    sample.timestamp_s = mid_s + config_.timing.time_tag_latency_ms / 1000.0;  // the sensor's tag
    sample.true_q_wxyz = std::array<double, 4>{true_q.w(), true_q.x(), true_q.y(), true_q.z()};
    std::vector<StarObservation> observations;
    constexpr int kWindowPx = 15;
    EstimatorOptions estimator;
    estimator.saturation_adu = static_cast<std::uint16_t>(
        std::min(std::exp2(config_.detector.adc_bits) - 1.0,
                 config_.detector.bias_adu + config_.detector.full_well_e / scene.gain_e_per_adu));
    const bool pattern = mode == StarSimulatorMode::StaticPattern && scene.stars.size() == catalogue.size();
    const bool single = mode == StarSimulatorMode::SingleStar && scene.stars.size() == 1;
    if (pattern || single) {
        for (std::size_t i = 0; i < scene.stars.size(); ++i) {
            const ExposureScene::Star &star = scene.stars[i];
            const PixelWindow window{static_cast<int>(std::lround(star.x_px)) - kWindowPx / 2,
                                     static_cast<int>(std::lround(star.y_px)) - kWindowPx / 2, kWindowPx, kWindowPx};
            if (window.x < 0 || window.y < 0 || window.x + kWindowPx > config_.optics.width_px
                || window.y + kWindowPx > config_.optics.height_px)
                continue;
            std::vector<std::uint16_t> pixels;
            Xoshiro256pp window_rng(window_seeds[i]);
            renderer_.render(scene, window, *background, pixels, window_rng);
            const auto spot = centroidWindow({pixels.data(), kWindowPx, kWindowPx, kWindowPx, window.x, window.y},
                                             CentroidEstimator::IterativeWeightedCog, estimator);
            if (!spot || (spot->flags & kSpotSaturated))
                continue;
            if (centroids_px)
                centroids_px->push_back({spot->x_px, spot->y_px});
            if (single)
                continue;  // one star gives no attitude
            const CatalogueStar &ref = catalogue[i];
            observations.push_back(
                {sensor_camera_.unproject({spot->x_px, spot->y_px}), Eigen::Vector3d(ref.x, ref.y, ref.z), 1.0});
        }
    }
    sample.star_count = static_cast<int>(observations.size());
    if (observations.size() >= 2) {
        const auto wxyz = toScalarFirst(solveQMethod(observations).attitude);
        sample.q_w = wxyz[0];
        sample.q_x = wxyz[1];
        sample.q_y = wxyz[2];
        sample.q_z = wxyz[3];
        sample.valid = true;
    }
    if (config_.clock == ClockMode::RealTime) {
        const double remaining_s = mid_s + 0.5 * exposure_s - nowS();
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(remaining_s, 0.0)));
    }
    return sample;
}

} // namespace starbench::hal::sim
