#pragma once

#include <vector>

namespace starbench {

// The 1-D pixel-integrated Gaussian: the fraction of a unit Gaussian of width sigma_px
// centred at centre_px that falls into each pixel [p - 0.5, p + 0.5], p = first_px ...
// first_px + count - 1, with its derivatives by the centre and by sigma. A 2-D circular
// spot is separable: fraction(col, row) = fx(col) * fy(row). The Gaussian fit and the
// Cramer-Rao bound share it, so the bound describes exactly the model that is fitted.
struct PixelFractions1D {
    std::vector<double> fraction;
    std::vector<double> d_centre;  // d fraction / d centre_px
    std::vector<double> d_sigma;   // d fraction / d sigma_px
};

// Fills `out` (resized to count). Requires sigma_px > 0.
void pixelIntegratedGaussian(double centre_px, double sigma_px, int first_px, int count, PixelFractions1D &out);

// The fractions alone (no derivatives), with erf to 1.5e-7 absolute: for callers that
// only steer a small correction with the model (the IWC S-curve removal).
void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, std::vector<double> &fraction);
// The same into a caller's buffer of `count` doubles (no allocation).
void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, double *fraction);

// A Gaussian weight exp(-d^2 / (2 sw^2)) sampled along one axis: the weight of the
// iterative weighted CoG, and of its noise-free model below.
class GaussianAxisWeight {
public:
    // Throws std::invalid_argument unless weight_sigma_px is a positive number.
    explicit GaussianAxisWeight(double weight_sigma_px);
    double sigmaPx() const { return sigma_px_; }
    // Weights of pixels 0 .. n-1 about centre_px into w (n doubles).
    void fill(double centre_px, int n, double *w) const;

private:
    double sigma_px_;
    double k_;           // -1 / (2 sw^2)
    double step_ratio_;  // exp(2 k)
};

// The noise-free IWC along one axis of n pixels for a star of width sigma_px at
// true_centre_px (the S-curve removal runs the estimator on this model). `scratch`
// holds n doubles.
// The centred second moment, about the weighted centroid, under the weights w:
double modelWeightedMoment(double true_centre_px, double sigma_px, int n, const double *w, double *scratch);
// The fixed point of the weighted centroid, by Newton steps from start_px (close to the
// star); `w` must hold the weights centred at start_px and is overwritten.
double modelWeightedFixedPoint(double true_centre_px, double sigma_px, const GaussianAxisWeight &weight,
                               double start_px, int n, double *w, double *scratch);

} // namespace starbench
