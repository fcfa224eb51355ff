#pragma once

#include <span>
#include <vector>

namespace starbench {

// The S-curve of a centroid estimator: the centroid residual as a function of the
// spot's sub-pixel phase (0 at a pixel centre, growing to 1 at the next), modelled as
// sum_k a_k sin(2 pi k phase) + b_k cos(2 pi k phase), k = 1..harmonics, and written as
// sum_k A_k sin(2 pi k phase + psi_k).
struct SCurveFit {
    int harmonics = 1;
    std::vector<double> sine_px;     // a_k
    std::vector<double> cosine_px;   // b_k
    std::vector<double> amplitude_px;  // A_k = sqrt(a_k^2 + b_k^2)
    std::vector<double> phase_rad;     // psi_k = atan2(b_k, a_k)
    double model_rms_px = 0.0;         // RMS of the model over a full period
    double residual_rms_px = 0.0;      // RMS of the folded points about the model
    std::vector<double> curve_phase;   // the model sampled over [0, 1], for plots
    std::vector<double> curve_px;

    double evaluate(double phase) const;
};

// Least-squares fit of the S-curve model to folded points (phase, residual). Throws
// std::invalid_argument when the spans differ in length, harmonics is not 1 or 2,
// there are fewer than 2 * harmonics + 1 points, or the phases do not sample the
// period well enough to separate the terms (for example all at the same phase).
// `what` names the data (an axis) in the messages.
SCurveFit fitSCurve(std::span<const double> phase, std::span<const double> residual_px, int harmonics,
                    int curve_points, const char *what);

} // namespace starbench
