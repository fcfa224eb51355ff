#include "hal/sim/spot_renderer.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal::sim {
namespace {

// Fraction of a 1-D Gaussian of width sigma, centred at `centre`, that falls on the
// pixel whose centre is `pixel` (the pixel spans pixel +- 0.5).
double pixelFraction(int pixel, double centre, double sigma)
{
    const double k = 1.0 / (std::sqrt(2.0) * sigma);
    return 0.5 * (std::erf((pixel + 0.5 - centre) * k) - std::erf((pixel - 0.5 - centre) * k));
}

} // namespace

double SpotRenderer::darkRateEPerS(double temperature_c) const
{
    return detector_.dark_current_e_per_s
           * std::exp2((temperature_c - detector_.dark_reference_c) / detector_.dark_doubling_c);
}

void SpotRenderer::render(const ExposureScene &scene, const PixelWindow &region,
                          std::vector<std::uint16_t> &pixels, std::mt19937_64 &rng) const
{
    const auto count = static_cast<std::size_t>(region.width) * static_cast<std::size_t>(region.height);
    pixels.resize(count);

    const double floor_e = (detector_.background_e_per_s + darkRateEPerS(scene.sensor_temperature_c))
                           * scene.exposure_s;

    // Separable PSF: per-column and per-row fractions, zero far from the star.
    std::vector<double> fx(static_cast<std::size_t>(region.width), 0.0);
    std::vector<double> fy(static_cast<std::size_t>(region.height), 0.0);
    const bool has_star = scene.star_x_px && scene.star_y_px && scene.star_electrons > 0.0;
    if (has_star) {
        const double sigma = spot_.psf_sigma_px;
        const double reach = 8.0 * sigma + 1.0;
        for (int c = 0; c < region.width; ++c) {
            const int col = region.x + c;
            if (std::fabs(col - *scene.star_x_px) <= reach)
                fx[static_cast<std::size_t>(c)] = pixelFraction(col, *scene.star_x_px, sigma);
        }
        for (int r = 0; r < region.height; ++r) {
            const int row = region.y + r;
            if (std::fabs(row - *scene.star_y_px) <= reach)
                fy[static_cast<std::size_t>(r)] = pixelFraction(row, *scene.star_y_px, sigma);
        }
    }

    const double read_var = detector_.read_noise_e * detector_.read_noise_e;
    const double adu_max = std::exp2(detector_.adc_bits) - 1.0;
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    auto draw_electrons = [&](double expected_e) {
        if (!detector_.shot_noise)
            return read_var > 0.0 ? expected_e + detector_.read_noise_e * unit_normal(rng) : expected_e;
        if (expected_e >= 10.0)
            return expected_e + std::sqrt(expected_e + read_var) * unit_normal(rng);
        std::poisson_distribution<int> shot(std::max(expected_e, 1e-12));
        return shot(rng) + detector_.read_noise_e * unit_normal(rng);
    };

    for (int r = 0; r < region.height; ++r) {
        const double row_fraction = fy[static_cast<std::size_t>(r)] * scene.star_electrons;
        std::uint16_t *out = pixels.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(region.width);
        for (int c = 0; c < region.width; ++c) {
            const double expected_e = floor_e + row_fraction * fx[static_cast<std::size_t>(c)];
            const double electrons = std::min(draw_electrons(expected_e), detector_.full_well_e);
            const double adu = detector_.bias_adu + electrons / detector_.gain_e_per_adu;
            out[c] = static_cast<std::uint16_t>(std::clamp(std::round(adu), 0.0, adu_max));
        }
    }
}

} // namespace starbench::hal::sim
