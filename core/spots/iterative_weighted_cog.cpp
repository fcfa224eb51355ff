// Iterative weighted centre of gravity (IWC): the centre of gravity of the whole window
// under a circular Gaussian weight that is re-centred on the estimate until it stops
// moving. The fixed point solves g(xc) = sum_k w_k(xc) s_k (x_k - xc) = 0; each step is
// a Newton step on g, so it converges in a few iterations instead of the plain
// re-centring's slow linear approach.
//
// Order of events: (1) with an unknown PSF, iterate under a 2 sigma weight while the
// width adapts (the weighted second moment M of a Gaussian image of width si under a
// weight of width sw is si^2 sw^2 / (si^2 + sw^2), which inverts to si), then correct
// that width with the noise-free model; (2) choose the weight factor with the least
// predicted variance (or take the fixed one) and iterate the position alone; (3) take
// flux and uncertainty from the last pass; (4) remove the S-curve.
//
// Sampling makes the plain fixed point an S-curve: the weighted product of a pixelised
// spot is narrower than the spot, and at sigma = 0.6 px with a 0.9 px weight the fixed
// point sits up to 0.017 px off the star. That error is a deterministic function of the
// sub-pixel phase and width, so the estimator removes it: it runs the same fixed point
// (and width estimate) on the noise-free pixel-integrated Gaussian model, which is
// separable and costs only 1-D sums, and moves the result by the model's error.
#include "core/spots/centroid_estimators.h"
#include "core/spots/pixel_integrated_gaussian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace starbench {
namespace {

// Gaussian weight along one axis, centred at centre_px, for pixels 0 .. n-1. Built by
// the recurrence w(d + 1) = w(d) exp(k (2 d + 1)) outwards from the centre pixel: four
// exponentials instead of n, and weights only ever shrink, so nothing overflows.
void axisWeights(double centre_px, double weight_sigma_px, int n, std::vector<double> &w)
{
    w.resize(static_cast<std::size_t>(n));
    const double k = -0.5 / (weight_sigma_px * weight_sigma_px);
    const int middle = std::clamp(static_cast<int>(std::lround(centre_px)), 0, n - 1);
    const double d0 = middle - centre_px;
    const double w0 = std::exp(k * d0 * d0);
    const double step_ratio = std::exp(2.0 * k);
    double weight = w0;
    double ratio = std::exp(k * (2.0 * d0 + 1.0));
    for (int i = middle; i < n; ++i) {
        w[static_cast<std::size_t>(i)] = weight;
        weight *= ratio;
        ratio *= step_ratio;
    }
    weight = w0;
    ratio = std::exp(k * (1.0 - 2.0 * d0));
    for (int i = middle - 1; i >= 0; --i) {
        weight *= ratio;
        ratio *= step_ratio;
        w[static_cast<std::size_t>(i)] = weight;
    }
}

struct WeightedSums {
    double s0 = 0.0;       // sum w s
    double sx = 0.0;       // sum w s dx
    double sy = 0.0;
    double sxx = 0.0;      // sum w s dx^2
    double syy = 0.0;
};

// Pixels whose weight is below this are left out: they add nothing but time.
constexpr double kNegligibleWeight = 1e-7;

// The range [first, last] of pixels along an axis whose weight is not negligible.
std::pair<int, int> weightedRange(const std::vector<double> &w)
{
    int first = 0;
    int last = static_cast<int>(w.size()) - 1;
    while (first < last && w[static_cast<std::size_t>(first)] < kNegligibleWeight)
        ++first;
    while (last > first && w[static_cast<std::size_t>(last)] < kNegligibleWeight)
        --last;
    return {first, last};
}

// Weighted sums over the background-subtracted window `signal` (row major, width wide).
WeightedSums weightedSums(const std::vector<double> &signal, int width, double cx, double cy,
                          const std::vector<double> &wx, const std::vector<double> &wy)
{
    WeightedSums sums;
    const auto [c0, c1] = weightedRange(wx);
    const auto [r0, r1] = weightedRange(wy);
    // Per-column factors, so the pixel loop is three multiply-adds (vectorisable).
    std::array<double, 3 * 64> stack_factors;
    std::vector<double> heap_factors;
    const int n = c1 - c0 + 1;
    double *factors = stack_factors.data();
    if (n > 64) {
        heap_factors.resize(static_cast<std::size_t>(3 * n));
        factors = heap_factors.data();
    }
    double *a = factors;
    double *b = factors + n;
    double *q = factors + 2 * n;
    for (int i = 0; i < n; ++i) {
        const double dx = c0 + i - cx;
        a[i] = wx[static_cast<std::size_t>(c0 + i)];
        b[i] = a[i] * dx;
        q[i] = b[i] * dx;
    }
    for (int r = r0; r <= r1; ++r) {
        const double *row = signal.data() + static_cast<std::ptrdiff_t>(r) * width + c0;
        double row_s0 = 0.0;
        double row_sx = 0.0;
        double row_sxx = 0.0;
        for (int i = 0; i < n; ++i) {
            const double v = row[i];
            row_s0 += a[i] * v;
            row_sx += b[i] * v;
            row_sxx += q[i] * v;
        }
        const double wr = wy[static_cast<std::size_t>(r)];
        const double dy = r - cy;
        sums.s0 += wr * row_s0;
        sums.sx += wr * row_sx;
        sums.sxx += wr * row_sxx;
        sums.sy += wr * row_s0 * dy;
        sums.syy += wr * row_s0 * dy * dy;
    }
    return sums;
}

// PSF sigma from the weighted second moment m under a weight of width sw (clamped).
double psfSigmaFromWeightedMoment(double m, double weight_sigma, double max_sigma_px)
{
    const double sw2 = weight_sigma * weight_sigma;
    const double image_var = m < 0.9 * sw2 ? m * sw2 / (sw2 - m) : 9.0 * sw2;
    return std::clamp(std::sqrt(std::max(image_var - 1.0 / 12.0, 0.0)), 0.3, max_sigma_px);
}

// The IWC fixed point and weighted second moment along one axis for the noise-free
// model of a star at true_centre (pixels 0 .. n-1), under a weight of width sw.
struct AxisFixedPoint {
    double centre = 0.0;
    double second_moment = 0.0;
};

AxisFixedPoint modelAxisFixedPoint(double true_centre, double sigma_px, double weight_sigma, int n,
                                   PixelFractions1D &model, std::vector<double> &w)
{
    pixelIntegratedFractions(true_centre, sigma_px, 0, n, model.fraction);
    AxisFixedPoint fixed{true_centre, 0.0};
    // Starts at the truth and the fixed point is within a few hundredths of a pixel:
    // two Newton steps reach it to well below 1e-5 px.
    for (int iteration = 0; iteration < 2; ++iteration) {
        axisWeights(fixed.centre, weight_sigma, n, w);
        double s0 = 0.0;
        double s1 = 0.0;
        double s2 = 0.0;
        for (int i = 0; i < n; ++i) {
            const double ws = w[static_cast<std::size_t>(i)] * model.fraction[static_cast<std::size_t>(i)];
            const double d = i - fixed.centre;
            s0 += ws;
            s1 += ws * d;
            s2 += ws * d * d;
        }
        fixed.second_moment = s2 / s0;
        fixed.centre += s1 / (s0 - s2 / (weight_sigma * weight_sigma));
    }
    return fixed;
}

// The weight factor (weight sigma / PSF sigma) that minimises the predicted variance of
// x for this spot: a narrow weight suits a background-limited spot, a wide one a
// photon-limited one (the unweighted CoG is efficient there). The variance of the
// fixed point, sum w^2 dx^2 var / (sum w s (1 - dx^2 / sw^2))^2 with var = noise^2 +
// N f / gain, is separable for the model spot, so each candidate costs 1-D sums only.
double bestWeightFactor(double centre_x, double centre_y, double sigma_px, double flux_adu, double noise_adu,
                        double gain, int width, int height)
{
    PixelFractions1D fx;
    PixelFractions1D fy;
    pixelIntegratedFractions(centre_x, sigma_px, 0, width, fx.fraction);
    pixelIntegratedFractions(centre_y, sigma_px, 0, height, fy.fraction);
    std::vector<double> wx;
    std::vector<double> wy;
    double best_factor = 1.5;
    double best_variance = 0.0;
    for (const double factor : {1.2, 1.4, 1.6, 1.8, 2.0, 2.3}) {
        const double sw = factor * sigma_px;
        // Skip weights whose product with the spot is narrower than 0.55 px: their
        // sampling S-curve grows steeply and its correction would hinge on sigma.
        const double image_var = sigma_px * sigma_px + 1.0 / 12.0;
        if (factor < 2.3 && image_var * sw * sw / (image_var + sw * sw) < 0.55 * 0.55)
            continue;
        axisWeights(centre_x, sw, width, wx);
        axisWeights(centre_y, sw, height, wy);
        double x_w2d2 = 0.0, x_w2d2f = 0.0, x_curv = 0.0, y_w2 = 0.0, y_w2f = 0.0, y_wf = 0.0;
        for (int c = 0; c < width; ++c) {
            const double d = c - centre_x;
            const double w = wx[static_cast<std::size_t>(c)];
            const double f = fx.fraction[static_cast<std::size_t>(c)];
            x_w2d2 += w * w * d * d;
            x_w2d2f += w * w * d * d * f;
            x_curv += w * f * (1.0 - d * d / (sw * sw));
        }
        for (int r = 0; r < height; ++r) {
            const double w = wy[static_cast<std::size_t>(r)];
            const double f = fy.fraction[static_cast<std::size_t>(r)];
            y_w2 += w * w;
            y_w2f += w * w * f;
            y_wf += w * f;
        }
        const double numerator = noise_adu * noise_adu * x_w2d2 * y_w2 + flux_adu / gain * x_w2d2f * y_w2f;
        const double denominator = flux_adu * x_curv * y_wf;
        const double variance = numerator / (denominator * denominator);
        if (best_variance == 0.0 || variance < best_variance) {
            best_variance = variance;
            best_factor = factor;
        }
    }
    return best_factor;
}

} // namespace

std::optional<SpotMeasurement> centroidIterativeWeightedCog(const ImageView16 &window,
                                                            const EstimatorOptions &options)
{
    validateEstimatorOptions(options);
    const auto found = findThresholdedSpot(window, cogOptionsOf(options));
    if (!found)
        return std::nullopt;
    SpotMeasurement spot = found->cog;
    const double background = spot.background_adu;
    const bool adapt_width = options.psf_sigma_px <= 0.0;
    const double max_sigma_px = 0.25 * std::min(window.width, window.height);
    double psf_sigma = adapt_width ? psfSigmaFromMoments(window, *found) : options.psf_sigma_px;
    double cx = spot.x_px - window.origin_x;
    double cy = spot.y_px - window.origin_y;

    std::vector<double> wx;
    std::vector<double> wy;
    WeightedSums sums;
    PixelFractions1D model;
    std::vector<double> model_w;
    int iterations = 0;
    // The background-subtracted window, converted once for all the passes below.
    std::vector<double> signal(static_cast<std::size_t>(window.width * window.height));
    for (int r = 0; r < window.height; ++r)
        for (int c = 0; c < window.width; ++c)
            signal[static_cast<std::size_t>(r * window.width + c)] = window.at(c, r) - background;
    // Newton steps on the fixed point under a weight of factor * psf_sigma until the
    // centre (and, when adapting, the width) moves less than the tolerances. wx, wy,
    // sums and last_sw are left as the last pass saw them. False if the spot is lost.
    double last_sw = 0.0;
    auto iterate = [&](double factor, bool adapt, double tolerance_px) {
        for (int i = 0; i < options.max_iterations; ++i) {
            ++iterations;
            const double sw = factor * psf_sigma;
            last_sw = sw;
            axisWeights(cx, sw, window.width, wx);
            axisWeights(cy, sw, window.height, wy);
            sums = weightedSums(signal, window.width, cx, cy, wx, wy);
            if (!(sums.s0 > 0.0))
                return false;
            // g'(xc) = -sum w s (1 - dx^2 / sw^2); plain re-centring where the curvature
            // is not clearly negative (far from the fixed point).
            const double dgx = sums.s0 - sums.sxx / (sw * sw);
            const double dgy = sums.s0 - sums.syy / (sw * sw);
            const double step_x = sums.sx / (dgx > 0.2 * sums.s0 ? dgx : sums.s0);
            const double step_y = sums.sy / (dgy > 0.2 * sums.s0 ? dgy : sums.s0);
            cx += std::clamp(step_x, -1.0, 1.0);
            cy += std::clamp(step_y, -1.0, 1.0);
            double width_change = 0.0;
            if (adapt) {
                const double next = psfSigmaFromWeightedMoment(0.5 * (sums.sxx + sums.syy) / sums.s0, sw, max_sigma_px);
                width_change = std::fabs(next - psf_sigma);
                psf_sigma = next;
            }
            if (cx < 0.0 || cy < 0.0 || cx > window.width - 1.0 || cy > window.height - 1.0)
                return false;
            if (std::fabs(step_x) < tolerance_px && std::fabs(step_y) < tolerance_px
                && width_change < 1e-3 * psf_sigma)
                return true;
        }
        return true;
    };

    if (adapt_width) {
        // The width is measured under a wide weight (2 sigma), where the moment inversion
        // is stable; narrow weights let it run away on small, pixel-centred spots.
        constexpr double kWidthFactor = 2.0;
        // The position only needs to be close here; the second stage refines it.
        if (!iterate(kWidthFactor, true, std::max(options.tolerance_px, 1e-3)))
            return std::nullopt;
        const double sw = last_sw;  // the weight the last width estimate was made under
        const double measured_sigma = psf_sigma;
        // The width whose noise-free model gives the same estimate (removes the
        // sampling error of the moment inversion, about 1 % at 0.6 px); two ratio steps,
        // as one leaves enough at 0.5 px to double the S-curve there.
        double true_sigma = measured_sigma;
        for (int i = 0; i < 2; ++i) {
            const double mx = modelAxisFixedPoint(cx, true_sigma, sw, window.width, model, model_w).second_moment;
            const double my = modelAxisFixedPoint(cy, true_sigma, sw, window.height, model, model_w).second_moment;
            const double model_estimate = psfSigmaFromWeightedMoment(0.5 * (mx + my), sw, max_sigma_px);
            true_sigma = std::clamp(true_sigma * measured_sigma / model_estimate, 0.1, max_sigma_px);
        }
        psf_sigma = true_sigma;
    }
    const double weight_factor = options.iwc_weight_factor > 0.0
                                     ? options.iwc_weight_factor
                                     : bestWeightFactor(cx, cy, psf_sigma, spot.energy_adu, spot.noise_adu,
                                                        options.gain_e_per_adu, window.width, window.height);
    if (!iterate(weight_factor, false, options.tolerance_px))
        return std::nullopt;

    // The last pass's weights and sums serve the flux and the uncertainty: its centre
    // is within the tolerance of the final one.
    const double weight_sigma = last_sw;
    const double measured_x = cx;
    const double measured_y = cy;
    const double sw2 = weight_sigma * weight_sigma;
    double var_x = 0.0;
    double var_y = 0.0;
    double var_s0 = 0.0;
    const double read_var = spot.noise_adu * spot.noise_adu;
    const auto [c0, c1] = weightedRange(wx);
    const auto [r0, r1] = weightedRange(wy);
    for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
            const double w = wx[static_cast<std::size_t>(c)] * wy[static_cast<std::size_t>(r)];
            const double var =
                read_var + std::max(signal[static_cast<std::size_t>(r * window.width + c)], 0.0) / options.gain_e_per_adu;
            const double w2var = w * w * var;
            var_x += w2var * (c - cx) * (c - cx);
            var_y += w2var * (r - cy) * (r - cy);
            var_s0 += w2var;
        }
    }
    const double dgx = sums.s0 - sums.sxx / sw2;
    const double dgy = sums.s0 - sums.syy / sw2;
    // Remove the sampling S-curve: subtract the error the noise-free model has at the
    // measured position. The chosen weights keep its slope with phase small (< 0.1), so
    // one evaluation leaves less than a tenth of it.
    // Skipped when the predicted amplitude, 4 pi sp^2 exp(-2 pi^2 sp^2) (si^2 + sw^2) / sw^2
    // with sp the product's width, is below 1e-5 px (wide spots).
    const double image_var = psf_sigma * psf_sigma + 1.0 / 12.0;
    const double product_var = image_var * sw2 / (image_var + sw2);
    const double amplitude = 4.0 * std::numbers::pi * product_var
                             * std::exp(-2.0 * std::numbers::pi * std::numbers::pi * product_var)
                             * (image_var + sw2) / sw2;
    double true_x = measured_x;
    double true_y = measured_y;
    if (amplitude > 1e-5) {
        true_x = 2.0 * measured_x
                 - modelAxisFixedPoint(measured_x, psf_sigma, weight_sigma, window.width, model, model_w).centre;
        true_y = 2.0 * measured_y
                 - modelAxisFixedPoint(measured_y, psf_sigma, weight_sigma, window.height, model, model_w).centre;
    }
    spot.x_px = window.origin_x + true_x;
    spot.y_px = window.origin_y + true_y;
    spot.sigma_x_px = std::sqrt(var_x) / std::fabs(dgx);
    spot.sigma_y_px = std::sqrt(var_y) / std::fabs(dgy);
    // The weight sees s0 = N sw^2 / (si^2 + sw^2) of a Gaussian image of width si.
    spot.energy_adu = sums.s0 * (image_var + sw2) / sw2;
    spot.snr = sums.s0 / std::sqrt(var_s0);
    spot.psf_sigma_px = psf_sigma;
    spot.iterations = iterations;
    return spot;
}

} // namespace starbench
