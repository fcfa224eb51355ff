#pragma once

#include "hal/api/turntable.h"
#include "hal/sim/sim_faults.h"

#include <cstdint>

namespace starbench::hal::sim {

// Parameters of the simulated bench, each with its unit. Defaults describe a typical
// very-high-precision sensor on a good two-axis table.

struct OpticsConfig {
    double field_of_view_deg = 20.0;  // across the columns
    int width_px = 2048;
    int height_px = 2048;
    // Where the optical axis meets the detector, from its centre ((W - 1) / 2, (H - 1) / 2).
    double principal_offset_x_px = 0.0;
    double principal_offset_y_px = 0.0;
    // Brown-Conrady distortion in normalised image coordinates (docs/GEOMETRY.md).
    double distortion_k1 = 0.0;
    double distortion_k2 = 0.0;
    double distortion_k3 = 0.0;
    double distortion_p1 = 0.0;
    double distortion_p2 = 0.0;
    // The focal plane moves with the sensor's temperature (thermal HSFE/LSFE source).
    double thermal_shift_x_px_per_c = 0.0;
    double thermal_shift_y_px_per_c = 0.0;
    double thermal_reference_c = 22.0;
    // Thermal hysteresis: the focal plane's extra shift, px, while the chamber's last
    // setpoint step was downwards (the down leg of a profile), against the up leg.
    double thermal_hysteresis_x_px = 0.0;
    double thermal_hysteresis_y_px = 0.0;
};

// How the sensor sits on the turntable: a small rotation from the table's inner stage
// to the sensor, M = Rz Ry Rx (docs/GEOMETRY.md).
struct MountingConfig {
    double about_x_arcsec = 0.0;
    double about_y_arcsec = 0.0;
    double about_z_arcsec = 0.0;
};

struct SpotConfig {
    double psf_sigma_x_px = 0.8;            // Gaussian PSF along the rows
    double psf_sigma_y_px = 0.8;            // and down the columns
    double defocus_sigma_px = 0.0;          // added in quadrature to both (a defocused spot)
    double mag6_photon_rate_per_s = 83333.3;  // photons per second from a magnitude-6 star
};

struct DetectorConfig {
    double quantum_efficiency = 0.6;        // electrons per photon
    double fill_factor = 1.0;               // sensitive fraction of each pixel (a centred square)
    double prnu_pct = 1.0;                  // pixel response non-uniformity, RMS
    double dsnu_pct = 1.0;                  // dark signal non-uniformity, RMS
    double hot_pixel_fraction = 1e-5;       // share of pixels with a high dark current
    double hot_pixel_dark_e_per_s = 2000.0;
    double read_noise_e = 5.0;
    double background_e_per_s = 200.0;      // stray light + simulator background, per pixel
    double dark_current_e_per_s = 5.0;      // per pixel, at dark_reference_c
    double dark_reference_c = 20.0;
    double dark_doubling_c = 7.0;           // dark current doubles every this many degrees
    double gain_e_per_adu = 1.0;
    double bias_adu = 100.0;
    int adc_bits = 16;
    double full_well_e = 60000.0;
    bool shot_noise = true;                 // photon and dark-current shot noise
};

struct TurntableConfig {
    double max_speed_deg_s = 10.0;
    double acceleration_deg_s2 = 20.0;
    double jitter_rms_arcsec = 0.1;         // position noise while holding
    double settle_amplitude_arcsec = 2.0;   // overshoot at the end of a move
    double settle_time_constant_s = 0.05;   // its exponential decay
    double settle_frequency_hz = 8.0;       // its ringing
    // Slow wander of the real position about the commanded one, per axis: a stationary
    // process with this RMS and an exponential autocorrelation of this time constant
    // (Ornstein-Uhlenbeck, table_wander.h). Over a 0.2 s settle window the default moves
    // a few thousandths of an arcsec, far below the 0.3 arcsec stability criterion.
    double wander_rms_arcsec = 0.05;
    double wander_correlation_time_s = 60.0;
    // The controller latches its encoders on each exposure of the sensor (a trigger line
    // from the sensor to the controller), and latchedPosition() returns them.
    bool exposure_latch = false;
    TurntableLimits limits;                 // soft limits, degrees: targets beyond are refused
    // Hard limits, degrees: where the limit switches stop an axis with a latched fault.
    // 2 deg beyond the default soft limits.
    TurntableLimits hard_limits{-32.0, 32.0, -32.0, 32.0};
};

// The lab: each reading is its mean plus a slow sinusoidal drift (amplitude, period).
struct EnvironmentConfig {
    double lab_temperature_c = 20.0;
    double temperature_drift_c = 0.2;        // amplitude of the slow drift
    double drift_period_s = 3600.0;
    double relative_humidity_pct = 50.0;
    double humidity_drift_pct = 1.0;         // amplitude, %RH
    double humidity_drift_period_s = 5400.0;
    double pressure_hpa = 1013.0;
    double pressure_drift_hpa = 0.5;         // amplitude
    double pressure_drift_period_s = 10800.0;
    double sensor_above_lab_c = 2.0;         // the sensor's electronics run warmer
    // The sensor follows the lab's temperature through a first-order lag (its thermal
    // mass); 0 follows at once. It starts in equilibrium with the lab.
    double sensor_time_constant_s = 600.0;
    // A thermal chamber around the sensor, as the environment device: once given a
    // setpoint its air (the device's temperature, in place of lab_temperature_c) approaches
    // it with a first-order response, and the sensor follows the air through
    // sensor_time_constant_s. Setpoints outside chamber_min_c .. chamber_max_c are refused.
    double chamber_time_constant_s = 300.0;
    double chamber_min_c = -40.0;
    double chamber_max_c = 80.0;
};

// The static multi-star simulator's pattern: the method's 13 stars (core/analysis's
// thirteenStarGeometry), or `star_count` others spread uniformly over the field.
struct StaticPatternConfig {
    int star_count = 13;
    double magnitude = 6.0;
    std::uint64_t seed = 7;  // for a pattern other than the 13 stars
    double outer_ring_fraction = 0.8;  // 13 stars: where the rings sit, as fractions of the half-field
    double inner_ring_fraction = 0.4;
};

// The sensor's time tags: each output (frame, attitude) is tagged this much after the
// middle of its exposure, as a sensor whose clock or read-out pipeline runs late would.
// The rate procedure measures it as a lag against the table's readback.
struct TimingConfig {
    double time_tag_latency_ms = 0.0;  // negative: tags early
};

enum class ClockMode {
    Virtual,   // time advances only with motion and exposure: runs as fast as the CPU allows
    RealTime,  // time is the wall clock: for the live GUI
};

struct SimConfig {
    OpticsConfig optics;
    MountingConfig mounting;
    SpotConfig spot;
    DetectorConfig detector;
    TurntableConfig turntable;
    EnvironmentConfig environment;
    FaultConfig faults;
    StaticPatternConfig pattern;
    TimingConfig timing;
    double attitude_rate_hz = 5.0;  // the sensor's attitude output
    double exposure_ms = 100.0;
    double star_magnitude = 6.0;
    // The magnitudes the simulated star simulator accepts (and states as its range).
    double star_magnitude_min = -2.0;
    double star_magnitude_max = 12.0;
    std::uint64_t seed = 1;
    ClockMode clock = ClockMode::Virtual;
};

// The default sensor with every noise source off: no shot, read or dark noise, no
// background, no fixed pattern or hot pixels, a still table and lab. Every error the
// method measures is zero on it but the centroid estimator's own S-curve, which HSFE
// sees (0.031" with IWC, docs/SIMULATOR.md); resources/profiles/ideal.json is the same bench.
SimConfig idealConfig();

} // namespace starbench::hal::sim
