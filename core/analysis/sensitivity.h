#pragma once

#include "core/analysis/confidence.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace starbench {

// Sensitivity against star magnitude (extends the method: docs/METHOD-NOTES.md,
// "Sensitivity"). At each magnitude of a ladder the star is presented at a few field
// positions, K captures each; a capture either finds the star (a detection) or does not.

// One capture of a sensitivity step.
struct SensitivityCapture {
    double x_px = 0.0;  // NaN when not detected
    double y_px = 0.0;
    bool detected = false;
    bool saturated = false;     // detected, but a spot pixel at the saturation value
    double energy_adu = 0.0;    // the estimator's flux, when detected
};

// One step: a magnitude at a field position.
struct SensitivityStep {
    double magnitude = 0.0;
    int position = 0;           // field position, 0.. (the plan's order)
    std::vector<SensitivityCapture> captures;
};

// The sensor's pixel noise and spot, for the Cramer-Rao bound beside the measured NEA. NaN
// (the default) for psf_sigma_px or pixel_noise_e: no bound is computed.
struct SensitivityNoiseModel {
    double psf_sigma_px = std::numeric_limits<double>::quiet_NaN();   // Gaussian PSF width
    // Per-pixel noise without the star, electrons RMS: sqrt(background + dark + read^2)
    // over an exposure (the ADC's quantisation is added by the bound itself).
    double pixel_noise_e = std::numeric_limits<double>::quiet_NaN();
    double gain_e_per_adu = 1.0;
    int window_px = 15;         // the centroid window the captures were measured in
};

struct SensitivityOptions {
    double detection_probability = 0.9;  // the limiting magnitude is where detection falls to this
    double confidence_level = 0.95;      // of the detection probability's Wilson interval
    SensitivityNoiseModel noise;
};

// One magnitude of the ladder, over all positions.
struct SensitivityAtMagnitude {
    double magnitude = 0.0;
    int trials = 0;                      // captures taken
    int detected = 0;
    int saturated = 0;                   // of the detected; left out of the NEA
    double detection_probability = 0.0;  // detected / trials
    ConfidenceInterval interval;         // Wilson score interval of the probability
    // Noise equivalent angle: the pooled within-position standard deviation of the
    // detected, unsaturated centroids (1 sigma); NaN with fewer than two at every position.
    double nea_x_px = std::numeric_limits<double>::quiet_NaN();
    double nea_y_px = std::numeric_limits<double>::quiet_NaN();
    double nea_x_arcsec = std::numeric_limits<double>::quiet_NaN();
    double nea_y_arcsec = std::numeric_limits<double>::quiet_NaN();
    double nea_degrees_of_freedom = 0.0;  // sum over positions of (detected - 1)
    // The Cramer-Rao bound at the same positions and flux, pooled as the NEA is (NaN
    // without a noise model or a flux reference).
    double bound_x_px = std::numeric_limits<double>::quiet_NaN();
    double bound_y_px = std::numeric_limits<double>::quiet_NaN();
    double electrons = std::numeric_limits<double>::quiet_NaN();  // the star's flux the bound assumes
};

struct SensitivityResult {
    std::vector<SensitivityAtMagnitude> magnitudes;  // brightest first
    int positions = 0;
    double pixel_angle_arcsec = 0.0;
    double detection_probability = 0.9;  // the level of the limiting magnitude
    // Where detection first falls below that level, interpolated linearly in the
    // probability between the two magnitudes around it; absent when it never falls below
    // within the ladder or is below at the brightest (limiting_note says which).
    std::optional<double> limiting_magnitude;
    std::string limiting_note;
    // The flux the bound scales from: the brightest magnitude with every capture detected
    // and none saturated, gain x the median energy there; NaN without one.
    double reference_magnitude = std::numeric_limits<double>::quiet_NaN();
    double reference_electrons = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::string> notes;
};

// Wilson score interval of a binomial proportion `successes` of `trials` at `level`.
// Throws std::invalid_argument for trials < 1, successes outside 0..trials or a level
// outside (0, 1).
ConfidenceInterval wilsonInterval(int successes, int trials, double level);

// The analysis. Throws std::invalid_argument for no steps, a step with no captures or a
// non-finite magnitude, a non-positive pixel angle, a detection probability or level
// outside (0, 1), or a noise model with a non-positive gain or a window under 3 px.
SensitivityResult analyseSensitivity(const std::vector<SensitivityStep> &steps, double pixel_angle_arcsec,
                                     const SensitivityOptions &options = {});

} // namespace starbench
