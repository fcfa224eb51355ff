#include "core/spots/pixel_integrated_gaussian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace starbench {

namespace {

// exp(-u_j^2) at the pixel edges u_j = (first - 0.5 + j - centre) k, j = 0 .. edges-1, by
// the recurrence g(j + 1) = g(j) r(j), r(j + 1) = r(j) exp(-2 k^2), run outwards from the
// edge nearest the centre so the values only ever shrink: four exponentials for all.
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
    for (std::size_t j = nearest; j < edges; ++j) {
        gaussian[j] = g;
        g *= r;
        r *= q;
    }
    g = g0;
    r = std::exp(2.0 * u0 * k - k * k);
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
    const double y = 1.0 - poly * gaussian;
    return x < 0.0 ? -y : y;
}

} // namespace

void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, std::vector<double> &fraction)
{
    const auto n = static_cast<std::size_t>(count);
    fraction.resize(n);
    const double k = 1.0 / (std::numbers::sqrt2 * sigma_px);
    EdgeBuffer gaussian(n + 1);
    edgeGaussians(centre_px, k, first_px, n + 1, gaussian.data);
    double erf_lo = erfWithGaussian((first_px - 0.5 - centre_px) * k, gaussian.data[0]);
    for (std::size_t i = 0; i < n; ++i) {
        const double erf_hi = erfWithGaussian((first_px + 0.5 + static_cast<double>(i) - centre_px) * k, gaussian.data[i + 1]);
        fraction[i] = 0.5 * (erf_hi - erf_lo);
        erf_lo = erf_hi;
    }
}

} // namespace starbench
