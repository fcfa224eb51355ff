#include "hal/sim/sim_world.h"

#include "core/geometry/turntable_kinematics.h"
#include "core/geometry/star_geometry.h"
#include "hal/api/device_fault.h"
#include "hal/sim/environment_drift.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <thread>

namespace starbench::hal::sim {

namespace {

BenchGeometry makeGeometry(const SimConfig &config)
{
    const OpticsConfig &o = config.optics;
    CameraConfig camera;
    camera.width_px = o.width_px;
    camera.height_px = o.height_px;
    camera.field_of_view_deg = o.field_of_view_deg;
    camera.principal_point_px = Eigen::Vector2d(0.5 * (o.width_px - 1) + o.principal_offset_x_px,
                                                0.5 * (o.height_px - 1) + o.principal_offset_y_px);
    camera.distortion = {o.distortion_k1, o.distortion_k2, o.distortion_k3, o.distortion_p1, o.distortion_p2};
    ::starbench::TurntableConfig table;
    table.mounting_about_x_arcsec = config.mounting.about_x_arcsec;
    table.mounting_about_y_arcsec = config.mounting.about_y_arcsec;
    table.mounting_about_z_arcsec = config.mounting.about_z_arcsec;
    return BenchGeometry(CameraModel::fromConfig(camera), TurntableKinematics(table));
}

std::vector<CatalogueStar> makeCatalogue(const SimConfig &config)
{
    const Angle fov = Angle::degrees(config.optics.field_of_view_deg);
    const std::vector<Eigen::Vector3d> directions =
        config.pattern.star_count == 13 ? thirteenStarGeometry(fov, config.pattern.outer_ring_fraction,
                                                                               config.pattern.inner_ring_fraction)
                                        : uniformStarGeometry(config.pattern.star_count, fov, config.pattern.seed);
    std::vector<CatalogueStar> stars;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const Eigen::Vector3d d = directions[i].normalized();
        stars.push_back({static_cast<int>(i + 1), d.x(), d.y(), d.z(), config.pattern.magnitude});
    }
    return stars;
}

} // namespace

SimWorld::SimWorld(const SimConfig &config)
    : config_(config), geometry_(makeGeometry(config)),
      clock_(config.clock),
      chamber_(config.environment.lab_temperature_c, config.environment.chamber_time_constant_s,
               config.environment.sensor_time_constant_s),
      rng_(config.seed), table_(config.turntable, config.seed), faults_(config.faults),
      renderer_(config.detector, config.spot, config.optics.width_px, config.optics.height_px, splitMix64(config.seed)),
      gain_e_per_adu_(config.detector.gain_e_per_adu), catalogue_(makeCatalogue(config)),
      sensor_camera_(CameraModel::fromFieldOfView(Angle::degrees(config.optics.field_of_view_deg),
                                                  config.optics.width_px, config.optics.height_px)),
      attitude_rate_hz_(config.attitude_rate_hz), exposure_ms_(config.exposure_ms),
      star_magnitude_(config.star_magnitude)
{
}

double SimWorld::nowS() const
{
    std::lock_guard lock(mutex_);
    return clock_.nowS();
}

void SimWorld::passTime(double duration_s)
{
    if (!(duration_s > 0.0))
        return;
    std::unique_lock lock(mutex_);
    if (clock_.mode() == ClockMode::Virtual) {
        clock_.pass(duration_s);
        return;
    }
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
}

void SimWorld::setFaults(const FaultConfig &faults)
{
    std::lock_guard lock(mutex_);
    faults_ = faults;
    if (!faults_.turntable_freeze)
        frozen_table_.reset();
}

FaultConfig SimWorld::faults() const
{
    std::lock_guard lock(mutex_);
    return faults_;
}

void SimWorld::tableLinkLocked(bool is_command)
{
    if (faults_.turntable_no_response)
        throw DeviceFault("turntable: no response (timeout)", DeviceFaultKind::Unreachable);
    if (faults_.turntable_comm_loss_after > 0 && table_commands_ >= faults_.turntable_comm_loss_after)
        throw DeviceFault("turntable: communication lost", DeviceFaultKind::Unreachable);
    if (is_command)
        ++table_commands_;
    if (is_command && faults_.turntable_freeze && !frozen_table_) {
        frozen_table_ = table_.status(clock_.nowS(), rng_);
        frozen_table_->moving = true;
        frozen_table_->in_position = false;
        frozen_table_->settled = false;
    }
}

void SimWorld::moveTable(const TurntablePosition &target)
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.moveTo(target, clock_.nowS(), faults_);
}

void SimWorld::jogTable(TurntableAxis axis, double delta_deg)
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.jog(axis, delta_deg, clock_.nowS(), faults_);
}

void SimWorld::homeTable()
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.home(clock_.nowS(), faults_);
}

void SimWorld::stopTable()
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.stop(clock_.nowS());
}

void SimWorld::emergencyStopTable()
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.emergencyStop(clock_.nowS());
}

void SimWorld::clearTableFault()
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.clearFault(clock_.nowS());
}

void SimWorld::setTableMotionProfile(double max_speed_deg_s, double acceleration_deg_s2)
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(true);
    table_.setMotionProfile(max_speed_deg_s, acceleration_deg_s2);
}

TurntableStatus SimWorld::tableStatus()
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(false);
    if (frozen_table_)
        return *frozen_table_;
    return table_.status(clock_.nowS(), rng_);
}

std::optional<TurntablePosition> SimWorld::latchedTablePosition(double exposure_mid_s, double tolerance_s)
{
    std::lock_guard lock(mutex_);
    tableLinkLocked(false);
    if (frozen_table_)
        return std::nullopt;
    const std::pair<double, TurntablePosition> *nearest = nullptr;
    for (const auto &entry : latched_)
        if (!nearest || std::abs(entry.first - exposure_mid_s) < std::abs(nearest->first - exposure_mid_s))
            nearest = &entry;
    if (!nearest || !(std::abs(nearest->first - exposure_mid_s) <= tolerance_s))
        return std::nullopt;
    return nearest->second;
}

bool SimWorld::waitTableStopped(double timeout_s)
{
    std::unique_lock lock(mutex_);
    tableLinkLocked(false);
    // A hung controller never reports the end of the move.
    const double end_s = frozen_table_ ? std::numeric_limits<double>::infinity() : table_.motionEndS();
    const double now = clock_.nowS();
    if (end_s <= now)
        return true;
    if (clock_.mode() == ClockMode::Virtual) {
        if (end_s - now > timeout_s) {
            clock_.advanceTo(now + timeout_s);
            return false;
        }
        clock_.advanceTo(end_s);
        return true;
    }
    lock.unlock();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        {
            std::lock_guard relock(mutex_);
            if (!frozen_table_ && !table_.isMoving(clock_.nowS()))
                return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

void SimWorld::setStarOn(bool on)
{
    std::lock_guard lock(mutex_);
    if (on && faults_.lamp_failure)
        throw DeviceFault("star simulator: lamp failure");
    star_on_ = on;
}

bool SimWorld::starOn() const
{
    std::lock_guard lock(mutex_);
    return star_on_ && !faults_.lamp_failure;
}

void SimWorld::setStarMagnitude(double magnitude)
{
    const MagnitudeRange range = starMagnitudeRange();
    if (!std::isfinite(magnitude) || magnitude < range.brightest || magnitude > range.faintest) {
        char text[96];
        std::snprintf(text, sizeof text, "star simulator magnitude must be between %g and %g, got %g", range.brightest,
                      range.faintest, magnitude);
        throw DeviceFault(text);
    }
    std::lock_guard lock(mutex_);
    star_magnitude_ = magnitude;
}

MagnitudeRange SimWorld::starMagnitudeRange() const
{
    return {config_.star_magnitude_min, config_.star_magnitude_max};
}

double SimWorld::starMagnitude() const
{
    std::lock_guard lock(mutex_);
    return star_magnitude_;
}

void SimWorld::setExposureMs(double exposure_ms)
{
    if (!std::isfinite(exposure_ms) || exposure_ms <= 0.0 || exposure_ms > 10000.0)
        throw DeviceFault("star sensor exposure must be in (0, 10000] ms, got " + std::to_string(exposure_ms) + " ms");
    std::lock_guard lock(mutex_);
    exposure_ms_ = exposure_ms;
}

double SimWorld::exposureMs() const
{
    std::lock_guard lock(mutex_);
    return exposure_ms_;
}

void SimWorld::setGainEPerAdu(double gain_e_per_adu)
{
    if (!std::isfinite(gain_e_per_adu) || gain_e_per_adu < 0.01 || gain_e_per_adu > 1000.0)
        throw DeviceFault("star sensor gain must be in [0.01, 1000] e-/ADU, got " + std::to_string(gain_e_per_adu));
    std::lock_guard lock(mutex_);
    gain_e_per_adu_ = gain_e_per_adu;
}

double SimWorld::gainEPerAdu() const
{
    std::lock_guard lock(mutex_);
    return gain_e_per_adu_;
}

std::shared_ptr<const AliasTable> SimWorld::backgroundTableLocked(const ExposureScene &scene)
{
    // The dark signal drifts with the sensor's temperature; a change of a hundredth of an
    // electron is far below what a pixel can show, so the table is kept until then.
    const BackgroundLevel level = renderer_.backgroundLevel(scene);
    const BackgroundLevel &old = background_level_;
    if (!background_table_ || std::fabs(level.expected_e - old.expected_e) > 0.01
        || level.gain_e_per_adu != old.gain_e_per_adu) {
        background_table_ = std::make_shared<const AliasTable>(makeBackgroundTable(level));
        background_level_ = level;
    }
    return background_table_;
}

double SimWorld::labTemperatureCLocked() const
{
    const EnvironmentConfig &ec = config_.environment;
    const double now_s = clock_.nowS();
    return chamber_.airC(now_s) + slowDrift(ec.temperature_drift_c, ec.drift_period_s, now_s);
}

double SimWorld::sensorTemperatureCLocked() const
{
    const EnvironmentConfig &ec = config_.environment;
    const double now_s = clock_.nowS();
    return chamber_.sensorC(now_s) + ec.sensor_above_lab_c
           + laggedDrift(ec.temperature_drift_c, ec.drift_period_s, ec.sensor_time_constant_s, now_s);
}

double SimWorld::sensorTemperatureC() const
{
    std::lock_guard lock(mutex_);
    return sensorTemperatureCLocked();
}

EnvironmentReading SimWorld::environment() const
{
    std::lock_guard lock(mutex_);
    const EnvironmentConfig &ec = config_.environment;
    const double now_s = clock_.nowS();
    const double pressure_hpa = ec.pressure_hpa + slowDrift(ec.pressure_drift_hpa, ec.pressure_drift_period_s, now_s);
    if (faults_.environment_out_of_range)
        return {26.5, 85.0, pressure_hpa, now_s};
    const double humidity_pct = std::clamp(
        ec.relative_humidity_pct + slowDrift(ec.humidity_drift_pct, ec.humidity_drift_period_s, now_s), 0.0, 100.0);
    return {labTemperatureCLocked(), humidity_pct, pressure_hpa, now_s};
}

void SimWorld::setChamberSetpointC(double setpoint_c)
{
    std::lock_guard lock(mutex_);
    const EnvironmentConfig &ec = config_.environment;
    if (!(setpoint_c >= ec.chamber_min_c && setpoint_c <= ec.chamber_max_c))
        throw DeviceFault("simulated chamber: setpoint " + std::to_string(setpoint_c) + " C is outside its range "
                          + std::to_string(ec.chamber_min_c) + " .. " + std::to_string(ec.chamber_max_c) + " C");
    chamber_.setSetpoint(setpoint_c, clock_.nowS());
}

std::optional<double> SimWorld::chamberSetpointC() const
{
    std::lock_guard lock(mutex_);
    return chamber_.setpoint();
}

ChamberRange SimWorld::chamberRange() const
{
    const EnvironmentConfig &ec = config_.environment;
    return {ec.chamber_min_c, ec.chamber_max_c, ec.chamber_time_constant_s + ec.sensor_time_constant_s};
}

void SimWorld::setStarSimulatorMode(StarSimulatorMode mode)
{
    std::lock_guard lock(mutex_);
    star_mode_ = mode;
}

StarSimulatorMode SimWorld::starSimulatorMode() const
{
    std::lock_guard lock(mutex_);
    return star_mode_;
}

void SimWorld::countCaptureLocked(double exposure_s)
{
    ++capture_count_;
    if (faults_.sensor_drop_every > 0 && capture_count_ % static_cast<std::uint64_t>(faults_.sensor_drop_every) == 0) {
        clock_.pass(exposure_s);
        throw DeviceFault("star sensor: frame " + std::to_string(capture_count_) + " dropped");
    }
}

ExposureScene SimWorld::sceneLocked(double mid_s, CaptureTruth &truth, Eigen::Matrix3d &attitude)
{
    ExposureScene scene;
    scene.exposure_s = exposure_ms_ / 1000.0;
    scene.sensor_temperature_c = sensorTemperatureCLocked();
    scene.gain_e_per_adu = gain_e_per_adu_;
    const TurntablePosition table = table_.actualPosition(mid_s, rng_);
    attitude = geometry_.kinematics().attitude({Angle::degrees(table.rotation_deg), Angle::degrees(table.tilt_deg)});
    truth = CaptureTruth{};
    truth.table_at_exposure = table;
    if (config_.turntable.exposure_latch) {
        latched_.emplace_back(mid_s, table);
        if (latched_.size() > kLatchedExposures)
            latched_.pop_front();
    }
    if (!star_on_ || faults_.lamp_failure)
        return scene;

    const OpticsConfig &o = config_.optics;
    const Eigen::Vector2d thermal_px = Eigen::Vector2d(o.thermal_shift_x_px_per_c, o.thermal_shift_y_px_per_c)
                                           * (scene.sensor_temperature_c - o.thermal_reference_c)
                                       + (chamber_.cooling() ? Eigen::Vector2d(o.thermal_hysteresis_x_px,
                                                                               o.thermal_hysteresis_y_px)
                                                             : Eigen::Vector2d::Zero());
    const double brighten = faults_.sensor_saturate ? 100.0 : 1.0;
    // While the table turns, each spot runs from where the table's angles at the start of
    // the exposure put it to where those at its end do (the rates of the profile, constant
    // over one exposure: a table holding a rate).
    const TurntablePosition rate_deg_s = table_.velocityDegS(mid_s);
    const bool moving = rate_deg_s.rotation_deg != 0.0 || rate_deg_s.tilt_deg != 0.0;
    auto table_at = [&](double fraction) {
        return TurntablePosition{table.rotation_deg + fraction * rate_deg_s.rotation_deg * scene.exposure_s,
                                 table.tilt_deg + fraction * rate_deg_s.tilt_deg * scene.exposure_s};
    };
    auto single_pixel = [&](const TurntablePosition &at) {
        return geometry_.pixelForTableAngles({Angle::degrees(at.rotation_deg), Angle::degrees(at.tilt_deg)});
    };
    auto pattern_pixel = [&](const TurntablePosition &at, const CatalogueStar &star) {
        const Eigen::Matrix3d a =
            geometry_.kinematics().attitude({Angle::degrees(at.rotation_deg), Angle::degrees(at.tilt_deg)});
        return geometry_.camera().project(a * Eigen::Vector3d(star.x, star.y, star.z));
    };
    auto add_star = [&](std::optional<Eigen::Vector2d> pixel, double magnitude, std::optional<Eigen::Vector2d> start,
                        std::optional<Eigen::Vector2d> end) {
        if (!pixel)
            return;
        *pixel += thermal_px;
        const Eigen::Vector2d smear = start && end ? Eigen::Vector2d(*end - *start) : Eigen::Vector2d::Zero();
        scene.stars.push_back({pixel->x(), pixel->y(),
                               config_.spot.mag6_photon_rate_per_s * std::pow(10.0, -0.4 * (magnitude - 6.0))
                                   * scene.exposure_s * brighten,
                               smear.x(), smear.y()});
        if (!truth.star_visible && geometry_.camera().isOnDetector(*pixel)) {
            truth.star_visible = true;
            truth.star_x_px = pixel->x();
            truth.star_y_px = pixel->y();
        }
    };
    const std::optional<Eigen::Vector2d> none;
    if (star_mode_ == StarSimulatorMode::SingleStar) {
        add_star(single_pixel(table), star_magnitude_, moving ? single_pixel(table_at(-0.5)) : none,
                 moving ? single_pixel(table_at(0.5)) : none);
    } else {
        for (const CatalogueStar &star : catalogue_)
            add_star(geometry_.camera().project(attitude * Eigen::Vector3d(star.x, star.y, star.z)), star.magnitude,
                     moving ? pattern_pixel(table_at(-0.5), star) : none,
                     moving ? pattern_pixel(table_at(0.5), star) : none);
    }
    return scene;
}

Frame SimWorld::expose(const PixelWindow &region, CaptureTruth *truth)
{
    std::unique_lock lock(mutex_);
    const double exposure_s = exposure_ms_ / 1000.0;
    const double mid_s = clock_.nowS() + 0.5 * exposure_s;
    countCaptureLocked(exposure_s);
    if (faults_.sensor_stuck && !last_frame_.pixels.empty()) {
        // The sensor's buffer stopped updating: the same pixels and counter, a new time.
        Frame stuck = last_frame_;
        stuck.timestamp_s = mid_s + config_.timing.time_tag_latency_ms / 1000.0;
        clock_.pass(exposure_s);
        return stuck;
    }

    CaptureTruth t;
    Eigen::Matrix3d attitude;
    const ExposureScene scene = sceneLocked(mid_s, t, attitude);
    Frame frame;
    frame.region = region;
    frame.timestamp_s = mid_s + config_.timing.time_tag_latency_ms / 1000.0;  // the sensor's tag
    frame.sequence = ++frame_sequence_;
    if (truth)
        *truth = t;
    frame.truth = FrameTruth{t.star_visible, t.star_x_px, t.star_y_px, t.table_at_exposure.rotation_deg,
                             t.table_at_exposure.tilt_deg};
    // Each frame's noise comes from its own generator, seeded from the world's: the frames
    // stay reproducible, and rendering runs without the lock so that the other devices
    // answer while a large frame is drawn.
    Xoshiro256pp frame_rng(rng_());
    const std::shared_ptr<const AliasTable> background = backgroundTableLocked(scene);
    if (clock_.mode() == ClockMode::Virtual)
        clock_.pass(exposure_s);
    lock.unlock();

    renderer_.render(scene, region, *background, frame.pixels, frame_rng);
    // Kept for the stuck-sensor fault, which may be switched on at any time; copied before
    // the rest of the exposure is slept out, so the copy does not lengthen the capture.
    lock.lock();
    last_frame_ = frame;
    lock.unlock();
    if (config_.clock == ClockMode::RealTime) {
        const double remaining_s = mid_s + 0.5 * exposure_s - nowS();
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(remaining_s, 0.0)));
    }
    return frame;
}

} // namespace starbench::hal::sim
