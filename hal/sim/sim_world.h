#pragma once

#include <array>
#include <vector>

#include "core/geometry/bench_geometry.h"
#include "hal/api/environment_monitor.h"
#include "hal/sim/chamber_response.h"
#include "hal/api/star_simulator.h"
#include "hal/api/star_sensor.h"
#include "hal/api/turntable.h"
#include "hal/sim/sim_clock.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/spot_renderer.h"
#include "hal/sim/table_motion.h"

#include <memory>
#include <Eigen/Geometry>
#include <deque>
#include <mutex>
#include <optional>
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
// random generator (the same seed and config give the same frames), with the fault
// modes of FaultConfig.
//
// Threading: every public method takes the world's mutex, so the devices that share a
// world may be called from any thread.
class SimWorld {
public:
    explicit SimWorld(const SimConfig &config);

    // The configuration the world was built with (later changes through the devices,
    // such as exposure or faults, are not reflected here).
    const SimConfig &config() const { return config_; }
    const CameraModel &camera() const { return geometry_.camera(); }
    // The true geometry of the simulated bench: optics, distortion and mounting.
    const BenchGeometry &geometry() const { return geometry_; }
    double nowS() const;
    // Lets time pass without doing anything: advances the virtual clock, or sleeps
    // (without holding the world) in real time.
    void passTime(double duration_s);

    // Fault modes, switchable at run time.
    void setFaults(const FaultConfig &faults);
    FaultConfig faults() const;

    // Turntable.
    void moveTable(const TurntablePosition &target);
    void jogTable(TurntableAxis axis, double delta_deg);
    void homeTable();
    void stopTable();
    void emergencyStopTable();
    void clearTableFault();
    void setTableMotionProfile(double max_speed_deg_s, double acceleration_deg_s2);
    TurntableStatus tableStatus();
    bool waitTableStopped(double timeout_s);
    // The table's position at the exposure centred nearest `exposure_mid_s`, when the
    // controller latches on exposures (TurntableConfig::exposure_latch) and one lies within
    // `tolerance_s`; the most recent kLatchedExposures are kept.
    std::optional<TurntablePosition> latchedTablePosition(double exposure_mid_s, double tolerance_s);

    // Star simulator.
    void setStarSimulatorMode(StarSimulatorMode mode);
    StarSimulatorMode starSimulatorMode() const;
    std::vector<CatalogueStar> catalogue() const { return catalogue_; }
    void setStarOn(bool on);
    bool starOn() const;
    void setStarMagnitude(double magnitude);  // within starMagnitudeRange(), else DeviceFault
    MagnitudeRange starMagnitudeRange() const;  // the config's star_magnitude_min .. _max
    double starMagnitude() const;

    // Star sensor: one exposure of `region` (already clipped to the detector).
    Frame expose(const PixelWindow &region, CaptureTruth *truth = nullptr);
    void setExposureMs(double exposure_ms);
    double exposureMs() const;
    void setGainEPerAdu(double gain_e_per_adu);
    double gainEPerAdu() const;
    double sensorTemperatureC() const;
    void setAttitudeRateHz(double rate_hz);
    double attitudeRateHz() const;
    // The next output of the sensor's attitude stream: one exposure of the static pattern,
    // its stars centroided in windows (IWC), turned into directions by the sensor's own
    // nominal camera model and solved by the q-method against the catalogue. With the
    // single star on, the sensor tracks that star in its window (no attitude: one star).
    // `true_attitude`, when given, receives the attitude the bench really had;
    // `centroids_px`, when given, the centroids (x, y) of the stars tracked (those the
    // solution used, or the single star); `truth`, when given, the exposure's truth.
    AttitudeSample nextAttitude(Eigen::Quaterniond *true_attitude = nullptr,
                                std::vector<std::array<double, 2>> *centroids_px = nullptr,
                                CaptureTruth *truth = nullptr);

    EnvironmentReading environment() const;
    // The chamber's setpoint (EnvironmentConfig); throws DeviceFault outside its range.
    void setChamberSetpointC(double setpoint_c);
    std::optional<double> chamberSetpointC() const;
    // Its range, and the sum of the air's and the sensor's time constants (the usual
    // first-order stand-in for two lags in series).
    ChamberRange chamberRange() const;

private:
    double labTemperatureCLocked() const;
    double sensorTemperatureCLocked() const;
    // Under the lock: what an exposure centred on `mid_s` sees (stars, temperature, gain),
    // the truth of it, and the attitude matrix of the table at that time.
    ExposureScene sceneLocked(double mid_s, CaptureTruth &truth, Eigen::Matrix3d &attitude);
    // Counts one capture against the drop fault; throws when this one is dropped.
    void countCaptureLocked(double exposure_s);
    // Counts a turntable command against the comm-loss fault; throws when the link is down.
    // A command under the freeze fault hangs the controller (frozen_table_).
    void tableLinkLocked(bool is_command);
    // The background table for this scene, rebuilt only when the level has moved.
    std::shared_ptr<const AliasTable> backgroundTableLocked(const ExposureScene &scene);

    const SimConfig config_;
    BenchGeometry geometry_;
    mutable std::mutex mutex_;
    SimClock clock_;
    ChamberResponse chamber_;
    mutable std::mt19937_64 rng_;
    TableMotion table_;
    FaultConfig faults_;
    int table_commands_ = 0;
    std::optional<TurntableStatus> frozen_table_;  // what a hung controller keeps reporting
    static constexpr std::size_t kLatchedExposures = 256;
    std::deque<std::pair<double, TurntablePosition>> latched_;  // (exposure middle, table)
    SpotRenderer renderer_;
    double gain_e_per_adu_;
    std::shared_ptr<const AliasTable> background_table_;
    BackgroundLevel background_level_;
    bool star_on_ = true;
    StarSimulatorMode star_mode_ = StarSimulatorMode::SingleStar;
    std::vector<CatalogueStar> catalogue_;
    CameraModel sensor_camera_;  // the sensor's own (nominal) model of its optics
    double attitude_rate_hz_;
    double last_attitude_s_ = -1e300;
    double exposure_ms_;
    double star_magnitude_;
    std::uint64_t frame_sequence_ = 0;
    std::uint64_t capture_count_ = 0;
    Frame last_frame_;
};

} // namespace starbench::hal::sim
