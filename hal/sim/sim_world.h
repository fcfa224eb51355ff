#pragma once

#include "core/geometry/camera_model.h"
#include "hal/api/environment_monitor.h"
#include "hal/api/star_sensor.h"
#include "hal/api/turntable.h"
#include "hal/sim/axis_motion.h"
#include "hal/sim/sim_clock.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/spot_renderer.h"

#include <mutex>
#include <random>
#include <string>

namespace starbench::hal::sim {

// The truth of a simulated capture: where the star really was.
struct CaptureTruth {
    bool star_visible = false;
    double star_x_px = 0.0;               // noise-free spot centre on the detector
    double star_y_px = 0.0;
    TurntablePosition table_at_exposure;  // actual table angles, jitter included
};

// The one simulated world that couples the simulated devices: the table's motion, the
// star's direction, the optics, the detector and the lab, on one clock and one seeded
// random generator (the same seed and config give the same frames).
//
// Threading: every public method takes the world's mutex, so the devices that share a
// world may be called from any thread.
class SimWorld {
public:
    explicit SimWorld(const SimConfig &config);

    // The configuration the world was built with (exposure and magnitude as first set).
    const SimConfig &config() const { return config_; }
    const CameraModel &camera() const { return camera_; }
    double nowS() const;

    // Turntable.
    void moveTable(const TurntablePosition &target);
    void jogTable(TurntableAxis axis, double delta_deg);
    void stopTable();
    void emergencyStopTable();
    void clearTableFault();
    TurntableStatus tableStatus() const;
    bool waitTableStopped(double timeout_s);

    // Star simulator.
    void setStarOn(bool on);
    bool starOn() const;
    void setStarMagnitude(double magnitude);
    double starMagnitude() const;

    // Star sensor: one exposure of `region` (already clipped to the detector).
    Frame expose(const PixelWindow &region, CaptureTruth *truth = nullptr);
    void setExposureMs(double exposure_ms);
    double exposureMs() const;
    double sensorTemperatureC() const;

    EnvironmentReading environment() const;

private:
    double labTemperatureCLocked() const;
    TurntablePosition tablePositionLocked(double time_s) const;
    void checkTargetLocked(const TurntablePosition &target) const;
    bool tableMovingLocked() const;

    const SimConfig config_;
    CameraModel camera_;
    SpotRenderer renderer_;
    mutable std::mutex mutex_;
    SimClock clock_;
    mutable std::mt19937_64 rng_;
    AxisMotion rotation_;
    AxisMotion tilt_;
    bool table_faulted_ = false;
    std::string table_fault_text_;
    bool star_on_ = true;
    double exposure_ms_;
    double star_magnitude_;
    std::uint64_t frame_sequence_ = 0;
};

} // namespace starbench::hal::sim
