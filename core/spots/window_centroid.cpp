#include "core/spots/window_centroid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

double median(std::vector<double> &values)
{
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    double m = *mid;
    if (values.size() % 2 == 0)
        m = 0.5 * (m + *std::max_element(values.begin(), mid));
    return m;
}

std::vector<double> borderPixels(const ImageView16 &w)
{
    std::vector<double> border;
    border.reserve(static_cast<std::size_t>(2 * (w.width + w.height)));
    for (int c = 0; c < w.width; ++c) {
        border.push_back(w.at(c, 0));
        border.push_back(w.at(c, w.height - 1));
    }
    for (int r = 1; r < w.height - 1; ++r) {
        border.push_back(w.at(0, r));
        border.push_back(w.at(w.width - 1, r));
    }
    return border;
}

} // namespace

std::optional<SpotMeasurement> centroidThresholdedCog(const ImageView16 &window,
                                                      const CogOptions &options)
{
    if (window.empty() || window.width < 3 || window.height < 3)
        throw std::invalid_argument("centroid window must be at least 3 x 3 pixels, got "
                                    + std::to_string(window.width) + " x "
                                    + std::to_string(window.height));

    std::vector<double> border = borderPixels(window);
    const double background = median(border);
    for (double &v : border)
        v = std::fabs(v - background);
    // MAD -> sigma for Gaussian noise; at least one ADU so a noiseless frame still works.
    const double noise = std::max(1.4826 * median(border), 1.0);
    const double threshold = background + options.threshold_sigma * noise;

    SpotMeasurement spot;
    spot.background_adu = background;
    spot.noise_adu = noise;

    // The spot is the 8-connected region above the threshold that holds the brightest
    // pixel: noise peaks elsewhere in the window do not pull the centroid.
    const PixelLocation peak = findBrightestPixel(window);
    if (peak.value <= threshold)
        return std::nullopt;
    std::vector<char> visited(static_cast<std::size_t>(window.width * window.height), 0);
    std::vector<std::pair<int, int>> stack{{peak.x - window.origin_x, peak.y - window.origin_y}};
    visited[static_cast<std::size_t>(stack.back().second * window.width + stack.back().first)] = 1;
    double sum_x = 0.0;
    double sum_y = 0.0;
    while (!stack.empty()) {
        const auto [c, r] = stack.back();
        stack.pop_back();
        const std::uint16_t raw = window.at(c, r);
        const double signal = raw - background;
        spot.energy_adu += signal;
        sum_x += signal * c;
        sum_y += signal * r;
        spot.peak_adu = std::max(spot.peak_adu, signal);
        spot.saturated = spot.saturated || raw >= options.saturation_adu;
        ++spot.pixel_count;
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                const int nc = c + dc;
                const int nr = r + dr;
                if (nc < 0 || nr < 0 || nc >= window.width || nr >= window.height)
                    continue;
                char &seen = visited[static_cast<std::size_t>(nr * window.width + nc)];
                if (!seen && window.at(nc, nr) > threshold) {
                    seen = 1;
                    stack.emplace_back(nc, nr);
                }
            }
        }
    }
    if (spot.pixel_count == 0)
        return std::nullopt;
    spot.x_px = window.origin_x + sum_x / spot.energy_adu;
    spot.y_px = window.origin_y + sum_y / spot.energy_adu;
    // Noise of the sum: read/background noise of each pixel plus the spot's shot noise
    // (in ADU at unit gain; a first-order figure, not a calibrated one).
    const double noise_of_sum = std::sqrt(spot.pixel_count * noise * noise + spot.energy_adu);
    spot.snr = spot.energy_adu / noise_of_sum;
    if (spot.snr < options.min_snr)
        return std::nullopt;
    return spot;
}

PixelLocation findBrightestPixel(const ImageView16 &image)
{
    if (image.empty())
        throw std::invalid_argument("cannot search an empty image for its brightest pixel");
    PixelLocation best{image.origin_x, image.origin_y, image.at(0, 0)};
    for (int r = 0; r < image.height; ++r) {
        const std::uint16_t *row = image.pixels + static_cast<std::ptrdiff_t>(r) * image.stride_px;
        const auto it = std::max_element(row, row + image.width);
        if (*it > best.value)
            best = {image.origin_x + static_cast<int>(it - row), image.origin_y + r, *it};
    }
    return best;
}

} // namespace starbench
