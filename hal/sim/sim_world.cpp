#include "hal/sim/sim_world.h"

#include "core/geometry/turntable_kinematics.h"
#include "hal/api/device_fault.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <thread>

namespace starbench::hal::sim {

SimWorld::SimWorld(const SimConfig &config)
    : config_(config),
      camera_(CameraModel::fromFieldOfView(Angle::degrees(config.optics.field_of_view_deg),
                                           config.optics.width_px, config.optics.height_px)),
      renderer_(config.detector, config.spot), clock_(config.clock), rng_(config.seed),
      exposure_ms_(config.exposure_ms), star_magnitude_(config.star_magnitude)
{
}

double SimWorld::nowS() const
{
    std::lock_guard lock(mutex_);
    return clock_.nowS();
}

TurntablePosition SimWorld::tablePositionLocked(double time_s) const
{
    const TurntableConfig &tc = config_.turntable;
    TurntablePosition p{rotation_.positionDeg(time_s), tilt_.positionDeg(time_s)};
    // Damped ringing after the end of each axis's move: the settling transient.
    auto settle_deg = [&](const AxisMotion &axis) {
        const double since_end_s = time_s - axis.endTimeS();
        if (axis.endTimeS() <= 0.0 || since_end_s < 0.0 || since_end_s > 10.0 * tc.settle_time_constant_s)
            return 0.0;
        return tc.settle_amplitude_arcsec / 3600.0 * std::exp(-since_end_s / tc.settle_time_constant_s)
               * std::cos(2.0 * std::numbers::pi * tc.settle_frequency_hz * since_end_s);
    };
    std::normal_distribution<double> jitter(0.0, tc.jitter_rms_arcsec / 3600.0);
    p.rotation_deg += settle_deg(rotation_) + jitter(rng_);
    p.tilt_deg += settle_deg(tilt_) + jitter(rng_);
    return p;
}

bool SimWorld::tableMovingLocked() const
{
    const double now = clock_.nowS();
    return rotation_.isMoving(now) || tilt_.isMoving(now);
}

void SimWorld::checkTargetLocked(const TurntablePosition &target) const
{
    if (table_faulted_)
        throw DeviceFault("turntable is faulted (" + table_fault_text_ + "); clear the fault first");
    if (!std::isfinite(target.rotation_deg) || !std::isfinite(target.tilt_deg))
        throw DeviceFault("turntable target is not a finite angle");
    const TurntableLimits &lim = config_.turntable.limits;
    if (!lim.contains(target)) {
        std::ostringstream msg;
        msg << "turntable target (rotation " << target.rotation_deg << " deg, tilt " << target.tilt_deg
            << " deg) is outside the soft limits (rotation " << lim.rotation_min_deg << ".."
            << lim.rotation_max_deg << " deg, tilt " << lim.tilt_min_deg << ".." << lim.tilt_max_deg
            << " deg)";
        throw DeviceFault(msg.str());
    }
}

void SimWorld::moveTable(const TurntablePosition &target)
{
    std::lock_guard lock(mutex_);
    checkTargetLocked(target);
    const double now = clock_.nowS();
    const TurntableConfig &tc = config_.turntable;
    rotation_.moveTo(target.rotation_deg, now, tc.max_speed_deg_s, tc.acceleration_deg_s2);
    tilt_.moveTo(target.tilt_deg, now, tc.max_speed_deg_s, tc.acceleration_deg_s2);
}

void SimWorld::jogTable(TurntableAxis axis, double delta_deg)
{
    TurntablePosition target;
    {
        std::lock_guard lock(mutex_);
        target = {rotation_.targetDeg(), tilt_.targetDeg()};
    }
    (axis == TurntableAxis::Rotation ? target.rotation_deg : target.tilt_deg) += delta_deg;
    moveTable(target);
}

void SimWorld::stopTable()
{
    std::lock_guard lock(mutex_);
    const double now = clock_.nowS();
    rotation_.stop(now, config_.turntable.acceleration_deg_s2);
    tilt_.stop(now, config_.turntable.acceleration_deg_s2);
}

void SimWorld::emergencyStopTable()
{
    std::lock_guard lock(mutex_);
    const double now = clock_.nowS();
    rotation_.halt(now);
    tilt_.halt(now);
    table_faulted_ = true;
    table_fault_text_ = "emergency stop";
}

void SimWorld::clearTableFault()
{
    std::lock_guard lock(mutex_);
    table_faulted_ = false;
    table_fault_text_.clear();
}

TurntableStatus SimWorld::tableStatus() const
{
    std::lock_guard lock(mutex_);
    TurntableStatus s;
    s.position = tablePositionLocked(clock_.nowS());
    s.moving = tableMovingLocked();
    s.faulted = table_faulted_;
    s.fault_text = table_fault_text_;
    return s;
}

bool SimWorld::waitTableStopped(double timeout_s)
{
    std::unique_lock lock(mutex_);
    const double end_s = std::max(rotation_.endTimeS(), tilt_.endTimeS());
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
            if (!tableMovingLocked())
                return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

void SimWorld::setStarOn(bool on)
{
    std::lock_guard lock(mutex_);
    star_on_ = on;
}

bool SimWorld::starOn() const
{
    std::lock_guard lock(mutex_);
    return star_on_;
}

void SimWorld::setStarMagnitude(double magnitude)
{
    if (!std::isfinite(magnitude) || magnitude < -2.0 || magnitude > 12.0)
        throw DeviceFault("star simulator magnitude must be between -2 and 12, got "
                          + std::to_string(magnitude));
    std::lock_guard lock(mutex_);
    star_magnitude_ = magnitude;
}

double SimWorld::starMagnitude() const
{
    std::lock_guard lock(mutex_);
    return star_magnitude_;
}

void SimWorld::setExposureMs(double exposure_ms)
{
    if (!std::isfinite(exposure_ms) || exposure_ms <= 0.0 || exposure_ms > 10000.0)
        throw DeviceFault("star sensor exposure must be in (0, 10000] ms, got "
                          + std::to_string(exposure_ms) + " ms");
    std::lock_guard lock(mutex_);
    exposure_ms_ = exposure_ms;
}

double SimWorld::exposureMs() const
{
    std::lock_guard lock(mutex_);
    return exposure_ms_;
}

double SimWorld::labTemperatureCLocked() const
{
    const EnvironmentConfig &ec = config_.environment;
    return ec.lab_temperature_c
           + ec.temperature_drift_c * std::sin(2.0 * std::numbers::pi * clock_.nowS() / ec.drift_period_s);
}

double SimWorld::sensorTemperatureC() const
{
    std::lock_guard lock(mutex_);
    return labTemperatureCLocked() + config_.environment.sensor_above_lab_c;
}

EnvironmentReading SimWorld::environment() const
{
    std::lock_guard lock(mutex_);
    return {labTemperatureCLocked(), config_.environment.relative_humidity_pct,
            config_.environment.pressure_hpa, clock_.nowS()};
}

Frame SimWorld::expose(const PixelWindow &region, CaptureTruth *truth)
{
    std::unique_lock lock(mutex_);
    const double exposure_s = exposure_ms_ / 1000.0;
    const double mid_s = clock_.nowS() + 0.5 * exposure_s;

    ExposureScene scene;
    scene.exposure_s = exposure_s;
    scene.sensor_temperature_c = labTemperatureCLocked() + config_.environment.sensor_above_lab_c;
    const TurntablePosition table = tablePositionLocked(mid_s);
    CaptureTruth t;
    t.table_at_exposure = table;
    if (star_on_) {
        const auto direction = starDirectionInSensor(
            {Angle::degrees(table.rotation_deg), Angle::degrees(table.tilt_deg)});
        if (const auto pixel = camera_.project(direction)) {
            scene.star_x_px = pixel->x();
            scene.star_y_px = pixel->y();
            scene.star_electrons = config_.spot.mag6_rate_e_per_s
                                   * std::pow(10.0, -0.4 * (star_magnitude_ - 6.0)) * exposure_s;
            t.star_visible = camera_.isOnDetector(*pixel);
            t.star_x_px = pixel->x();
            t.star_y_px = pixel->y();
        }
    }

    Frame frame;
    frame.region = region;
    frame.timestamp_s = mid_s;
    frame.sequence = ++frame_sequence_;
    if (truth)
        *truth = t;
    // Each frame's noise comes from its own generator, seeded from the world's: the frames
    // stay reproducible, and rendering runs without the lock so that the other devices
    // answer while a large frame is drawn.
    std::mt19937_64 frame_rng(rng_());
    if (clock_.mode() == ClockMode::Virtual)
        clock_.pass(exposure_s);
    lock.unlock();

    renderer_.render(scene, region, frame.pixels, frame_rng);
    if (config_.clock == ClockMode::RealTime) {
        const double remaining_s = mid_s + 0.5 * exposure_s - nowS();
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(remaining_s, 0.0)));
    }
    return frame;
}

} // namespace starbench::hal::sim
