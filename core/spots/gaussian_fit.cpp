// Weighted least-squares fit of a pixel-integrated circular Gaussian,
//   mu_k = B + A * fx(col; x, s) * fy(row; y, s),
// to the whole window, for x, y, A (total), B (background) and s (PSF sigma), by
// Levenberg-Marquardt. The weights are 1 / (noise^2 + max(A f_k, 0) / gain) from the
// current model (not from the data, which would bias bright pixels low); at the fixed
// point this solves sum (d_k - mu_k) / var_k * d mu_k / d theta = 0, whose covariance is
// the inverse of the Fisher information the Cramer-Rao bound is built from.
#include "core/spots/centroid_estimators.h"
#include "core/spots/pixel_integrated_gaussian.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace starbench {
namespace {

constexpr int kParameters = 5;  // x, y, A, B, s
using Vector5 = Eigen::Matrix<double, kParameters, 1>;
using Matrix5 = Eigen::Matrix<double, kParameters, kParameters>;

struct Linearisation {
    Matrix5 normal = Matrix5::Zero();  // J^T W J
    Vector5 gradient = Vector5::Zero();  // J^T W r
    double chi2_old_weights = 0.0;  // chi^2 of this model under the previous weights
    double chi2_own_weights = 0.0;  // chi^2 of this model under its own weights
};

// One pass over the window at parameters p: chi^2 under the previous weights (to accept
// or reject the step) and the normal equations under the weights of p (for the next).
Linearisation linearise(const ImageView16 &window, const Vector5 &p, double read_var, double gain,
                        std::vector<double> &weights, PixelFractions1D &fx, PixelFractions1D &fy)
{
    pixelIntegratedGaussian(p[0], p[4], 0, window.width, fx);
    pixelIntegratedGaussian(p[1], p[4], 0, window.height, fy);
    const double amplitude = p[2];
    const double background = p[3];
    Linearisation lin;
    Vector5 d;
    for (int r = 0; r < window.height; ++r) {
        const std::uint16_t *row = window.pixels + static_cast<std::ptrdiff_t>(r) * window.stride_px;
        const double fyr = fy.fraction[r];
        const double dyr = fy.d_centre[r];
        const double syr = fy.d_sigma[r];
        for (int c = 0; c < window.width; ++c) {
            const std::size_t k = static_cast<std::size_t>(r * window.width + c);
            const double f = fx.fraction[c] * fyr;
            const double residual = row[c] - (background + amplitude * f);
            lin.chi2_old_weights += weights[k] * residual * residual;
            const double weight = 1.0 / (read_var + std::max(amplitude * f, 0.0) / gain);
            weights[k] = weight;
            lin.chi2_own_weights += weight * residual * residual;
            d << amplitude * fx.d_centre[c] * fyr, amplitude * fx.fraction[c] * dyr, f, 1.0,
                amplitude * (fx.d_sigma[c] * fyr + fx.fraction[c] * syr);
            lin.normal.selfadjointView<Eigen::Upper>().rankUpdate(d, weight);
            lin.gradient += (weight * residual) * d;
        }
    }
    lin.normal = lin.normal.selfadjointView<Eigen::Upper>();
    return lin;
}

bool insideWindow(const Vector5 &p, const ImageView16 &window)
{
    return p[0] >= -0.5 && p[1] >= -0.5 && p[0] <= window.width - 0.5 && p[1] <= window.height - 0.5
           && p[2] > 0.0 && p[4] <= 0.5 * std::max(window.width, window.height);
}

} // namespace

std::optional<SpotMeasurement> centroidGaussianFit(const ImageView16 &window, const EstimatorOptions &options)
{
    requireWindow(window, 5, "Gaussian-fit");
    validateEstimatorOptions(options);
    const auto found = findThresholdedSpot(window, cogOptionsOf(options));
    if (!found)
        return std::nullopt;
    SpotMeasurement spot = found->cog;
    const double read_var = spot.noise_adu * spot.noise_adu;
    const double gain = options.gain_e_per_adu;

    Vector5 p;
    p << spot.x_px - window.origin_x, spot.y_px - window.origin_y, spot.energy_adu, spot.background_adu,
        options.psf_sigma_px > 0.0 ? options.psf_sigma_px : psfSigmaFromMoments(window, *found);
    std::vector<double> weights(static_cast<std::size_t>(window.width * window.height), 0.0);
    PixelFractions1D fx;
    PixelFractions1D fy;
    Linearisation current = linearise(window, p, read_var, gain, weights, fx, fy);
    std::vector<double> trial_weights = weights;
    double lambda = 1e-3;
    int iteration = 0;
    while (iteration < options.max_iterations) {
        ++iteration;
        Matrix5 damped = current.normal;
        damped.diagonal() *= 1.0 + lambda;
        const Vector5 step = damped.ldlt().solve(current.gradient);
        if (!step.allFinite())
            return std::nullopt;
        Vector5 trial = p + step;
        // A PSF cannot be sharper than the optics allow: without this floor a faint,
        // nearly one-pixel spot lets the fit collapse sigma and lose the position.
        trial[4] = std::max(trial[4], options.fit_min_psf_sigma_px);
        bool accepted = false;
        if (insideWindow(trial, window)) {
            trial_weights = weights;
            Linearisation next = linearise(window, trial, read_var, gain, trial_weights, fx, fy);
            // Both chi^2 under the current model's weights, to compare like with like.
            accepted = next.chi2_old_weights <= current.chi2_own_weights;
            if (accepted) {
                p = trial;
                current = next;
                weights.swap(trial_weights);
                lambda = std::max(lambda * 0.1, 1e-7);
            }
        }
        if (!accepted)
            lambda *= 10.0;
        if (accepted && std::fabs(step[0]) < options.tolerance_px && std::fabs(step[1]) < options.tolerance_px)
            break;
        if (lambda > 1e8)
            break;
    }
    if (!insideWindow(p, window))
        return std::nullopt;

    // Covariance from the normal equations at the solution (weights of the final model).
    const Matrix5 covariance = current.normal.ldlt().solve(Matrix5::Identity());
    spot.x_px = window.origin_x + p[0];
    spot.y_px = window.origin_y + p[1];
    spot.energy_adu = p[2];
    spot.peak_adu += spot.background_adu - p[3];
    spot.background_adu = p[3];
    spot.psf_sigma_px = p[4];
    spot.sigma_x_px = std::sqrt(std::max(covariance(0, 0), 0.0));
    spot.sigma_y_px = std::sqrt(std::max(covariance(1, 1), 0.0));
    spot.snr = p[2] / std::sqrt(std::max(covariance(2, 2), 1e-300));
    spot.iterations = iteration;
    return spot;
}

} // namespace starbench
