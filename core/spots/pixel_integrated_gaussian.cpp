#include "core/spots/pixel_integrated_gaussian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace starbench {

namespace {

// exp(-u_j^2) at the pixel edges u_j = (first - 0.5 + j - centre) k, j = 0 .. edges-1, by
// the recurrence g(j + 1) = g(j) r(j), r(j + 1) = r(j) exp(-2 k^2), run outwards from the
// edge nearest the centre so the values only ever shrink: three exponentials for all.
void edgeGaussians(double centre_px, double k, int first_px, std::size_t edges, double *gaussian)
{
    auto u_of = [&](std::size_t j) { return (first_px - 0.5 + static_cast<double>(j) - centre_px) * k; };
    const auto nearest = static_cast<std::size_t>(
        std::clamp(std::lround(centre_px + 0.5 - first_px), 0l, static_cast<long>(edges) - 1));
    const double q = std::exp(-2.0 * k * k);
    const double u0 = u_of(nearest);
    const double g0 = std::exp(-u0 * u0);
    double g = g0;
    double r = std::exp(-2.0 * u0 * k - k * k);
    const double r_first = r;
    for (std::size_t j = nearest; j < edges; ++j) {
        gaussian[j] = g;
        g *= r;
        r *= q;
    }
    g = g0;
    // The inward ratio is q over the outward one (their exponents sum to -2 k^2),
    // unless that one under- or overflowed (a very narrow spot, a centre far outside).
    r = r_first > 1e-280 && r_first < 1e280 ? q / r_first : std::exp(2.0 * u0 * k - k * k);
    for (std::size_t j = nearest; j-- > 0;) {
        g *= r;
        r *= q;
        gaussian[j] = g;
    }
}

// Edge buffer on the stack for windows up to 128 px, on the heap beyond.
struct EdgeBuffer {
    explicit EdgeBuffer(std::size_t edges)
    {
        if (edges > stack.size()) {
            heap.resize(edges);
            data = heap.data();
        }
    }
    std::array<double, 129> stack{};
    std::vector<double> heap;
    double *data = stack.data();
};

} // namespace

void pixelIntegratedGaussian(double centre_px, double sigma_px, int first_px, int count, PixelFractions1D &out)
{
    const auto n = static_cast<std::size_t>(count);
    out.fraction.resize(n);
    out.d_centre.resize(n);
    out.d_sigma.resize(n);
    // With u = (edge - centre) / (sqrt(2) sigma): fraction = (erf(u_hi) - erf(u_lo)) / 2,
    // d/d centre = (exp(-u_lo^2) - exp(-u_hi^2)) / (sqrt(2 pi) sigma),
    // d/d sigma  = (u_lo exp(-u_lo^2) - u_hi exp(-u_hi^2)) / (sqrt(pi) sigma).
    const double k = 1.0 / (std::numbers::sqrt2 * sigma_px);
    const double d_centre_scale = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * sigma_px);
    const double d_sigma_scale = 1.0 / (std::sqrt(std::numbers::pi) * sigma_px);
    EdgeBuffer gaussian(n + 1);
    edgeGaussians(centre_px, k, first_px, n + 1, gaussian.data);
    double u_lo = (first_px - 0.5 - centre_px) * k;
    double erf_lo = std::erf(u_lo);
    double exp_lo = gaussian.data[0];
    for (std::size_t i = 0; i < n; ++i) {
        const double u_hi = (first_px + 0.5 + static_cast<double>(i) - centre_px) * k;
        const double erf_hi = std::erf(u_hi);
        const double exp_hi = gaussian.data[i + 1];
        out.fraction[i] = 0.5 * (erf_hi - erf_lo);
        out.d_centre[i] = d_centre_scale * (exp_lo - exp_hi);
        out.d_sigma[i] = d_sigma_scale * (u_lo * exp_lo - u_hi * exp_hi);
        u_lo = u_hi;
        erf_lo = erf_hi;
        exp_lo = exp_hi;
    }
}

namespace {

// erf(x) to 1.5e-7 absolute (Abramowitz & Stegun 7.1.26) from x and exp(-x^2): a
// polynomial only, with the exponential supplied by the caller's recurrence.
double erfWithGaussian(double x, double gaussian)
{
    const double t = 1.0 / (1.0 + 0.3275911 * std::fabs(x));
    const double poly = t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
    return std::copysign(1.0 - poly * gaussian, x);
}

} // namespace

void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, std::vector<double> &fraction)
{
    fraction.resize(static_cast<std::size_t>(count));
    pixelIntegratedFractions(centre_px, sigma_px, first_px, count, fraction.data());
}

void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, double *fraction)
{
    const auto n = static_cast<std::size_t>(count);
    const double k = 1.0 / (std::numbers::sqrt2 * sigma_px);
    EdgeBuffer gaussian(n + 1);
    edgeGaussians(centre_px, k, first_px, n + 1, gaussian.data);
    // erf at every edge first (independent, so the loop vectorises), then the differences.
    double *edge_erf = gaussian.data;
    for (std::size_t j = 0; j <= n; ++j)
        edge_erf[j] = erfWithGaussian((first_px - 0.5 + static_cast<double>(j) - centre_px) * k, gaussian.data[j]);
    for (std::size_t i = 0; i < n; ++i)
        fraction[i] = 0.5 * (edge_erf[i + 1] - edge_erf[i]);
}

GaussianAxisWeight::GaussianAxisWeight(double weight_sigma_px)
    : sigma_px_(weight_sigma_px), k_(-0.5 / (weight_sigma_px * weight_sigma_px)), step_ratio_(std::exp(2.0 * k_))
{
    if (!(weight_sigma_px > 0.0) || !std::isfinite(weight_sigma_px))
        throw std::invalid_argument("Gaussian weight sigma must be a positive number of pixels, got "
                                    + std::to_string(weight_sigma_px));
}

// Weights of pixels 0 .. n-1 about centre_px, by the recurrence
// w(d + 1) = w(d) exp(k (2 d + 1)) outwards from the centre pixel: two exponentials
// per call, and weights only ever shrink, so nothing overflows.
void GaussianAxisWeight::fill(double centre_px, int n, double *w) const
{
    const int middle = std::clamp(static_cast<int>(std::lround(centre_px)), 0, n - 1);
    const double d0 = middle - centre_px;
    const double w0 = std::exp(k_ * d0 * d0);
    const double ratio_out = std::exp(k_ * (2.0 * d0 + 1.0));
    double weight = w0;
    double ratio = ratio_out;
    for (int i = middle; i < n; ++i) {
        w[i] = weight;
        weight *= ratio;
        ratio *= step_ratio_;
    }
    // The inward ratio exp(k (1 - 2 d0)) is step_ratio / ratio_out (|d0| <= 1/2 keeps
    // ratio_out far from underflow unless the weight is absurdly narrow).
    weight = w0;
    ratio = ratio_out > 1e-280 ? step_ratio_ / ratio_out : std::exp(k_ * (1.0 - 2.0 * d0));
    for (int i = middle - 1; i >= 0; --i) {
        weight *= ratio;
        ratio *= step_ratio_;
        w[i] = weight;
    }
}

namespace {

// The pixels [first, last] of an axis of n where a spot of width sigma_px at centre_px
// puts more than ~1e-10 of its flux: the model sums need no others.
std::pair<int, int> modelRange(double centre_px, double sigma_px, int n)
{
    const double half_width = 6.5 * sigma_px + 1.0;
    return {std::max(0, static_cast<int>(std::floor(centre_px - half_width))),
            std::min(n - 1, static_cast<int>(std::ceil(centre_px + half_width)))};
}

} // namespace

// The centred weighted second moment, about the weighted centroid, that the noise-free
// model of a star at true_centre (pixels 0 .. n-1) shows under the weights w.
double modelWeightedMoment(double true_centre, double sigma_px, int n, const double *w, double *fraction)
{
    const auto [first, last] = modelRange(true_centre, sigma_px, n);
    pixelIntegratedFractions(true_centre, sigma_px, first, last - first + 1, fraction);
    double s0 = 0.0;
    double s1 = 0.0;
    double s2 = 0.0;
    for (int i = first; i <= last; ++i) {
        const double ws = w[i] * fraction[i - first];
        const double d = i - true_centre;  // about the star, so nothing cancels
        s0 += ws;
        s1 += ws * d;
        s2 += ws * d * d;
    }
    const double mean = s1 / s0;
    return s2 / s0 - mean * mean;
}

// The IWC fixed point along one axis for the noise-free model of a star at true_centre
// (pixels 0 .. n-1). `w` holds weights centred at start (close to true_centre); it is
// overwritten. A Newton step from within a few hundredths of a pixel leaves about
// step^2 / 5 (noise-free); a second one is taken when that could exceed 1e-6 px.
double modelWeightedFixedPoint(double true_centre, double sigma_px, const GaussianAxisWeight &weight, double start, int n,
                               double *w, double *fraction)
{
    const auto [first, last] = modelRange(true_centre, sigma_px, n);
    pixelIntegratedFractions(true_centre, sigma_px, first, last - first + 1, fraction);
    const double sw2 = weight.sigmaPx() * weight.sigmaPx();
    double centre = start;
    for (int iteration = 0; iteration < 2; ++iteration) {
        if (iteration > 0)
            weight.fill(centre, n, w);
        double s0 = 0.0;
        double s1 = 0.0;
        double s2 = 0.0;
        for (int i = first; i <= last; ++i) {
            const double ws = w[i] * fraction[i - first];
            const double d = i - centre;
            s0 += ws;
            s1 += ws * d;
            s2 += ws * d * d;
        }
        const double step = s1 / (s0 - s2 / sw2);
        centre += step;
        if (std::fabs(step) < 2e-3)
            break;
    }
    return centre;
}

} // namespace starbench
