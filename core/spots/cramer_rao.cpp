#include "core/spots/cramer_rao.h"

#include "core/spots/pixel_integrated_gaussian.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr int kParameters = 5;  // x, y, N, background, sigma
using Fisher = Eigen::Matrix<double, kParameters, kParameters>;

void checkPsf(const PsfModel &psf, double x_px, double y_px, int window_px)
{
    auto positive = [](double v, const char *name) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw std::invalid_argument(std::string("Cramer-Rao bound: ") + name + " must be positive, got "
                                        + std::to_string(v));
    };
    auto non_negative = [](double v, const char *name) {
        if (!(v >= 0.0) || !std::isfinite(v))
            throw std::invalid_argument(std::string("Cramer-Rao bound: ") + name + " must be >= 0, got "
                                        + std::to_string(v));
    };
    positive(psf.sigma_px, "sigma_px");
    positive(psf.total_e, "total_e");
    positive(psf.gain_e_per_adu, "gain_e_per_adu");
    non_negative(psf.background_e_per_px, "background_e_per_px");
    non_negative(psf.read_noise_e, "read_noise_e");
    if (window_px < 3)
        throw std::invalid_argument("Cramer-Rao bound: window must be at least 3 px, got "
                                    + std::to_string(window_px));
    if (!std::isfinite(x_px) || !std::isfinite(y_px))
        throw std::invalid_argument("Cramer-Rao bound: spot position must be finite");
}

// Fisher information of (x, y, N, b, sigma) summed over the window's pixels:
// I_ij = sum_k (d mu_k / d theta_i)(d mu_k / d theta_j) / variance_k.
Fisher fisherInformation(const PsfModel &psf, double x_px, double y_px, int window_px)
{
    const int first_col = static_cast<int>(std::lround(x_px)) - window_px / 2;
    const int first_row = static_cast<int>(std::lround(y_px)) - window_px / 2;
    PixelFractions1D fx;
    PixelFractions1D fy;
    pixelIntegratedGaussian(x_px, psf.sigma_px, first_col, window_px, fx);
    pixelIntegratedGaussian(y_px, psf.sigma_px, first_row, window_px, fy);
    const double extra_variance = psf.read_noise_e * psf.read_noise_e + psf.gain_e_per_adu * psf.gain_e_per_adu / 12.0;
    const double n = psf.total_e;
    Fisher info = Fisher::Zero();
    Eigen::Matrix<double, kParameters, 1> d;
    for (int r = 0; r < window_px; ++r) {
        for (int c = 0; c < window_px; ++c) {
            const double f = fx.fraction[c] * fy.fraction[r];
            const double mu = psf.background_e_per_px + n * f;
            d << n * fx.d_centre[c] * fy.fraction[r], n * fx.fraction[c] * fy.d_centre[r], f, 1.0,
                n * (fx.d_sigma[c] * fy.fraction[r] + fx.fraction[c] * fy.d_sigma[r]);
            info.noalias() += d * d.transpose() / (mu + extra_variance);
        }
    }
    return info;
}

} // namespace

CentroidBound centroidCramerRaoBound(const PsfModel &psf, double x_px, double y_px, int window_px)
{
    checkPsf(psf, x_px, y_px, window_px);
    const Fisher info = fisherInformation(psf, x_px, y_px, window_px);
    const Fisher covariance = info.ldlt().solve(Fisher::Identity());
    return {std::sqrt(covariance(0, 0)), std::sqrt(covariance(1, 1))};
}

CentroidBound centroidCramerRaoBoundKnownPsf(const PsfModel &psf, double x_px, double y_px, int window_px)
{
    checkPsf(psf, x_px, y_px, window_px);
    const Fisher info = fisherInformation(psf, x_px, y_px, window_px);
    const Eigen::Matrix2d covariance = info.topLeftCorner<2, 2>().inverse();
    return {std::sqrt(covariance(0, 0)), std::sqrt(covariance(1, 1))};
}

} // namespace starbench
