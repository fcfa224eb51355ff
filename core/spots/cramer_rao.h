#pragma once

namespace starbench {

// A circular Gaussian star spot on a detector, in electrons.
struct PsfModel {
    double sigma_px;               // Gaussian width before pixel integration
    double total_e;                // electrons in the whole spot
    double background_e_per_px;    // sky / stray-light electrons per pixel (bias excluded)
    double read_noise_e;           // read noise sigma per pixel
    double gain_e_per_adu = 1.0;   // sets the ADC quantisation noise, gain^2 / 12 e^2
};

struct CentroidBound {
    double sigma_x_px;
    double sigma_y_px;
};

// Cramer-Rao lower bound on the centroid of a pixel-integrated Gaussian spot at
// (x_px, y_px), measured in a window_px x window_px window centred on the pixel nearest
// to it (only the sub-pixel phase matters). The Fisher information is summed over the
// window's pixels with mu_k = background + N * fraction_k and variance
// mu_k + read_noise^2 + gain^2 / 12; the parameters are x, y, N, background and sigma,
// so the bound is the one for an estimator that must also find flux, background and
// width (the Gaussian fit's situation). Throws std::invalid_argument for a non-positive
// or NaN sigma, flux or gain, a negative background or read noise, a window smaller than
// 3 px, or a non-finite position.
CentroidBound centroidCramerRaoBound(const PsfModel &psf, double x_px, double y_px, int window_px);

// The same bound when N, background and sigma are known (only x and y estimated):
// never larger than centroidCramerRaoBound.
CentroidBound centroidCramerRaoBoundKnownPsf(const PsfModel &psf, double x_px, double y_px, int window_px);

} // namespace starbench
