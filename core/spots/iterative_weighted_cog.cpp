// Iterative weighted centre of gravity (IWC): the centre of gravity of the whole window
// under a circular Gaussian weight that is re-centred on the estimate until it stops
// moving. The fixed point solves g(xc) = sum_k w_k(xc) s_k (x_k - xc) = 0; each step is
// a Newton step on g, so it converges in a few iterations instead of the plain
// re-centring's slow linear approach.
//
// Order of events: (1) with an unknown PSF, one pass under a 2 sigma weight centred on
// the thresholded CoG gives the width: the centred weighted second moment M of a
// Gaussian image of width si under a weight of width sw is si^2 sw^2 / (si^2 + sw^2)
// wherever the weight sits, which inverts to si (repeated only while the start width was
// more than 20 % off); that width is corrected with the noise-free model; (2) the weight factor
// with the least predicted variance is chosen in closed form (or the fixed one taken)
// and the position iterated alone; (3) flux and uncertainty come from the last pass;
// (4) the S-curve is removed.
//
// Sampling makes the plain fixed point an S-curve: the weighted product of a pixelised
// spot is narrower than the spot, and at sigma = 0.6 px with a 0.9 px weight the fixed
// point sits up to 0.017 px off the star. That error is a deterministic function of the
// sub-pixel phase and width, so the estimator removes it: it runs the same fixed point
// (and width estimate) on the noise-free pixel-integrated Gaussian model, which is
// separable and costs only 1-D sums, and moves the result by the model's error.
//
// The window is 2-D but the weight is separable, w(x, y) = wx(x) wy(y): every pass costs
// two 1-D weight vectors (a few exponentials) and multiply-adds over the pixels.
// Scratch space lives on the stack for windows up to 64 x 64.
#include "core/spots/centroid_estimators.h"
#include "core/spots/pixel_integrated_gaussian.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace starbench {
namespace {

constexpr std::size_t kStackAxis = 64;            // pixels along one axis on the stack
constexpr std::size_t kStackWindow = 64 * 64;     // pixels of a window on the stack

// Pixels whose weight is below this are left out: they add nothing but time.
constexpr double kNegligibleWeight = 1e-7;

// The range [first, last] of pixels along an axis whose weight is not negligible.
std::pair<int, int> weightedRange(const double *w, int n)
{
    int first = 0;
    int last = n - 1;
    while (first < last && w[first] < kNegligibleWeight)
        ++first;
    while (last > first && w[last] < kNegligibleWeight)
        --last;
    return {first, last};
}

struct WeightedSums {
    double s0 = 0.0;   // sum w s
    double sx = 0.0;   // sum w s dx
    double sy = 0.0;
    double sxx = 0.0;  // sum w s dx^2
    double syy = 0.0;
};

// Adds weight * row[i] to column[i] for three weights at once. Every column sum is its
// own chain, so the compiler vectorises this without reassociating any sum (a row-wise
// dot product would be one long serial dependency).
void accumulateColumns(const double *__restrict row, int n, double w0, double w1, double w2,
                       double *__restrict col0, double *__restrict col1, double *__restrict col2)
{
    for (int i = 0; i < n; ++i) {
        col0[i] += w0 * row[i];
        col1[i] += w1 * row[i];
        col2[i] += w2 * row[i];
    }
}

// Weighted sums over the background-subtracted window `signal` (row major, width wide)
// about (cx, cy), with the weights wx, wy centred there: column sums under the row
// weight first, then one 1-D pass over the columns.
WeightedSums weightedSums(const double *signal, int width, int height, double cx, double cy, const double *wx,
                          const double *wy)
{
    const auto [c0, c1] = weightedRange(wx, width);
    const auto [r0, r1] = weightedRange(wy, height);
    const int n = c1 - c0 + 1;
    ScratchBuffer<double, 3 * kStackAxis> columns(static_cast<std::size_t>(3 * n));
    double *col_s = columns.data();  // sum over rows of wy s
    double *col_sy = col_s + n;      // ... wy dy s
    double *col_syy = col_s + 2 * n; // ... wy dy^2 s
    std::fill(col_s, col_s + 3 * n, 0.0);
    for (int r = r0; r <= r1; ++r) {
        const double dy = r - cy;
        const double wr = wy[r];
        accumulateColumns(signal + static_cast<std::ptrdiff_t>(r) * width + c0, n, wr, wr * dy, wr * dy * dy, col_s,
                          col_sy, col_syy);
    }
    WeightedSums sums;
    for (int i = 0; i < n; ++i) {
        const double dx = c0 + i - cx;
        const double a = wx[c0 + i];
        sums.s0 += a * col_s[i];
        sums.sx += a * dx * col_s[i];
        sums.sxx += a * dx * dx * col_s[i];
        sums.sy += a * col_sy[i];
        sums.syy += a * col_syy[i];
    }
    return sums;
}

// PSF sigma from the centred weighted second moment m under a weight of width sw (clamped).
double psfSigmaFromWeightedMoment(double m, double weight_sigma, double max_sigma_px)
{
    const double sw2 = weight_sigma * weight_sigma;
    const double image_var = m < 0.9 * sw2 ? m * sw2 / (sw2 - m) : 9.0 * sw2;
    return std::clamp(std::sqrt(std::max(image_var - 1.0 / 12.0, 0.0)), 0.3, max_sigma_px);
}

} // namespace

std::optional<SpotMeasurement> centroidIterativeWeightedCog(const ImageView16 &window,
                                                            const EstimatorOptions &options)
{
    validateEstimatorOptions(options);
    requireWindow(window, 3, "centroid");
    const int width = window.width;
    const int height = window.height;
    const auto window_px = static_cast<std::size_t>(width * height);
    ScratchBuffer<int, kStackWindow> spot_pixels(window_px);
    const auto found = measureThresholdedSpot(window, cogOptionsOf(options), spot_pixels.data());
    if (!found)
        return std::nullopt;
    SpotMeasurement spot = found->cog;
    const double background = spot.background_adu;
    const bool adapt_width = options.psf_sigma_px <= 0.0;
    const double max_sigma_px = 0.25 * std::min(width, height);
    // Start width from the thresholded spot's moments (pixel width removed).
    double psf_sigma = adapt_width
                           ? std::max(std::sqrt(std::max(0.5 * found->radial_moment_px2 - 1.0 / 12.0, 0.0)), 0.3)
                           : options.psf_sigma_px;
    double cx = spot.x_px - window.origin_x;
    double cy = spot.y_px - window.origin_y;

    // The background-subtracted window, converted once for all the passes below.
    ScratchBuffer<double, kStackWindow> signal(window_px);
    for (int r = 0; r < height; ++r) {
        const std::uint16_t *row = window.pixels + static_cast<std::ptrdiff_t>(r) * window.stride_px;
        for (int c = 0; c < width; ++c)
            signal[static_cast<std::size_t>(r * width + c)] = row[c] - background;
    }
    const auto axis_px = static_cast<std::size_t>(std::max(width, height));
    ScratchBuffer<double, kStackAxis> wx(axis_px);
    ScratchBuffer<double, kStackAxis> wy(axis_px);
    ScratchBuffer<double, kStackAxis> model(axis_px);
    WeightedSums sums;
    int iterations = 0;
    // One pass: weights of width sw centred on (cx, cy) into wx, wy and their sums.
    // Returns the Newton step of the fixed point (plain re-centring where the curvature
    // g'(xc) = -sum w s (1 - dx^2 / sw^2) is not clearly negative, far from it), or
    // nothing when the weight sees no signal.
    auto pass = [&](const GaussianAxisWeight &weight) -> std::optional<std::pair<double, double>> {
        ++iterations;
        weight.fill(cx, width, wx.data());
        weight.fill(cy, height, wy.data());
        sums = weightedSums(signal.data(), width, height, cx, cy, wx.data(), wy.data());
        if (!(sums.s0 > 0.0))
            return std::nullopt;
        const double sw2 = weight.sigmaPx() * weight.sigmaPx();
        const double dgx = sums.s0 - sums.sxx / sw2;
        const double dgy = sums.s0 - sums.syy / sw2;
        return std::pair{std::clamp(sums.sx / (dgx > 0.2 * sums.s0 ? dgx : sums.s0), -1.0, 1.0),
                         std::clamp(sums.sy / (dgy > 0.2 * sums.s0 ? dgy : sums.s0), -1.0, 1.0)};
    };
    auto inside = [&] { return cx >= 0.0 && cy >= 0.0 && cx <= width - 1.0 && cy <= height - 1.0; };

    if (adapt_width) {
        // The width is measured under a wide weight (2 sigma), where the moment inversion
        // is stable; narrow weights let it run away on small, pixel-centred spots. The
        // centred moment does not depend on where the weight sits, so one pass suffices
        // unless the start width was more than 20 % off (then the weight is re-sized and
        // re-centred).
        constexpr double kWidthFactor = 2.0;
        double measured_sigma = psf_sigma;
        double sw = 0.0;
        for (int i = 0; i < options.max_iterations; ++i) {
            sw = kWidthFactor * psf_sigma;
            const auto step = pass(GaussianAxisWeight(sw));
            if (!step)
                return std::nullopt;
            const double mean_x = sums.sx / sums.s0;
            const double mean_y = sums.sy / sums.s0;
            const double moment = 0.5 * (sums.sxx + sums.syy) / sums.s0 - 0.5 * (mean_x * mean_x + mean_y * mean_y);
            measured_sigma = psfSigmaFromWeightedMoment(moment, sw, max_sigma_px);
            cx += step->first;
            cy += step->second;
            if (!inside())
                return std::nullopt;
            // A weight of 1.6 .. 2.4 times the measured width is wide enough.
            const bool settled = std::fabs(measured_sigma - psf_sigma) < 0.2 * measured_sigma;
            psf_sigma = measured_sigma;
            if (settled)
                break;
        }
        // The width whose noise-free model, at the estimate and under the same weights,
        // gives the same measurement (removes the sampling error of the moment
        // inversion, about 1 % at 0.6 px). A second ratio step only when the first moved
        // the width by more than half a per cent (narrow spots).
        double true_sigma = measured_sigma;
        for (int i = 0; i < 2; ++i) {
            const double mx = modelWeightedMoment(cx, true_sigma, width, wx.data(), model.data());
            const double my = modelWeightedMoment(cy, true_sigma, height, wy.data(), model.data());
            const double ratio = measured_sigma / psfSigmaFromWeightedMoment(0.5 * (mx + my), sw, max_sigma_px);
            true_sigma = std::clamp(true_sigma * ratio, 0.1, max_sigma_px);
            if (std::fabs(ratio - 1.0) < 5e-3)
                break;
        }
        psf_sigma = true_sigma;
    }
    const double weight_factor =
        options.iwc_weight_factor > 0.0
            ? options.iwc_weight_factor
            : iwcWeightFactorFor(psf_sigma, spot.energy_adu, spot.noise_adu, options.gain_e_per_adu);
    const GaussianAxisWeight weight(weight_factor * psf_sigma);
    // Newton steps under the position weight until the centre is within the tolerance
    // of the fixed point. wx, wy and sums are left as the last pass saw them, centred at
    // (last_cx, last_cy).
    double last_cx = cx;
    double last_cy = cy;
    const double newton_done_px = std::max(options.tolerance_px, std::sqrt(options.tolerance_px / 20.0));
    for (int i = 0; i < options.max_iterations; ++i) {
        last_cx = cx;
        last_cy = cy;
        const auto step = pass(weight);
        if (!step)
            return std::nullopt;
        cx += step->first;
        cy += step->second;
        if (!inside())
            return std::nullopt;
        // The residual after a Newton step is about K step^2, with K up to ~20 / px seen
        // on faint spots, so a step below sqrt(tolerance / 20) already leaves less than
        // the tolerance: stop without another pass.
        if (std::fabs(step->first) < newton_done_px && std::fabs(step->second) < newton_done_px)
            break;
    }

    // The last pass's weights serve the flux and the uncertainty: its centre is within
    // one small step (< newton_done_px) of the final one. var_k = noise^2 + max(s_k, 0) / gain, so the read
    // noise part is separable and only the shot noise needs a pass over the pixels.
    const double weight_sigma = weight.sigmaPx();
    const double sw2 = weight_sigma * weight_sigma;
    const double read_var = spot.noise_adu * spot.noise_adu;
    const double inverse_gain = 1.0 / options.gain_e_per_adu;
    const auto [c0, c1] = weightedRange(wx.data(), width);
    const auto [r0, r1] = weightedRange(wy.data(), height);
    const int n = c1 - c0 + 1;
    // Column sums of the shot variance max(s, 0) under wy^2 and wy^2 dy^2 (as in weightedSums).
    ScratchBuffer<double, 2 * kStackAxis> columns(static_cast<std::size_t>(2 * n));
    double *__restrict col_w2 = columns.data();
    double *__restrict col_w2dy2 = columns.data() + n;
    std::fill(col_w2, col_w2 + 2 * n, 0.0);
    double y_w2 = 0.0;
    double y_w2d2 = 0.0;
    for (int r = r0; r <= r1; ++r) {
        const double *__restrict row = signal.data() + static_cast<std::ptrdiff_t>(r) * width + c0;
        const double wr2 = wy[static_cast<std::size_t>(r)] * wy[static_cast<std::size_t>(r)];
        const double wr2dy2 = wr2 * (r - cy) * (r - cy);
        y_w2 += wr2;
        y_w2d2 += wr2dy2;
        for (int i = 0; i < n; ++i) {
            const double shot = std::max(row[i], 0.0);
            col_w2[i] += wr2 * shot;
            col_w2dy2[i] += wr2dy2 * shot;
        }
    }
    double x_w2 = 0.0, x_w2d2 = 0.0, shot_x = 0.0, shot_y = 0.0, shot_s0 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double dx = c0 + i - cx;
        const double w2 = wx[static_cast<std::size_t>(c0 + i)] * wx[static_cast<std::size_t>(c0 + i)];
        x_w2 += w2;
        x_w2d2 += w2 * dx * dx;
        shot_s0 += w2 * col_w2[i];
        shot_x += w2 * dx * dx * col_w2[i];
        shot_y += w2 * col_w2dy2[i];
    }
    const double var_x = read_var * x_w2d2 * y_w2 + inverse_gain * shot_x;
    const double var_y = read_var * x_w2 * y_w2d2 + inverse_gain * shot_y;
    const double var_s0 = read_var * x_w2 * y_w2 + inverse_gain * shot_s0;
    const double dgx = sums.s0 - sums.sxx / sw2;
    const double dgy = sums.s0 - sums.syy / sw2;
    // Remove the sampling S-curve: subtract the error the noise-free model has at the
    // measured position. The chosen weights keep its slope with phase small (< 0.1), so
    // one evaluation leaves less than a tenth of it. The model's Newton steps start
    // from the last pass's centre, whose weights wx, wy are at hand.
    // Skipped when the predicted amplitude, 4 pi sp^2 exp(-2 pi^2 sp^2) (si^2 + sw^2) / sw^2
    // with sp the product's width, is below 1e-5 px (wide spots).
    const double image_var = psf_sigma * psf_sigma + 1.0 / 12.0;
    const double product_var = image_var * sw2 / (image_var + sw2);
    const double amplitude = 4.0 * std::numbers::pi * product_var
                             * std::exp(-2.0 * std::numbers::pi * std::numbers::pi * product_var)
                             * (image_var + sw2) / sw2;
    double true_x = cx;
    double true_y = cy;
    if (amplitude > 1e-5) {
        true_x = 2.0 * cx - modelWeightedFixedPoint(cx, psf_sigma, weight, last_cx, width, wx.data(), model.data());
        true_y = 2.0 * cy - modelWeightedFixedPoint(cy, psf_sigma, weight, last_cy, height, wy.data(), model.data());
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
