#include "core/spots/window_centroid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

// Median of small integer samples (in place); the mean of the two middle values when even.
double medianOf(int *begin, int *end)
{
    int *mid = begin + (end - begin) / 2;
    std::nth_element(begin, mid, end);
    double m = *mid;
    if ((end - begin) % 2 == 0)
        m = 0.5 * (m + *std::max_element(begin, mid));
    return m;
}

void checkCogOptions(const CogOptions &options)
{
    if (!(options.threshold_sigma > 0.0) || !std::isfinite(options.threshold_sigma))
        throw std::invalid_argument("centroid threshold_sigma must be a positive number, got "
                                    + std::to_string(options.threshold_sigma));
    if (!(options.gain_e_per_adu > 0.0) || !std::isfinite(options.gain_e_per_adu))
        throw std::invalid_argument("centroid gain_e_per_adu must be a positive number, got "
                                    + std::to_string(options.gain_e_per_adu));
    if (std::isnan(options.min_snr))
        throw std::invalid_argument("centroid min_snr must not be NaN");
}

} // namespace

void requireWindow(const ImageView16 &window, int min_px, const char *what)
{
    if (window.empty() || window.width < min_px || window.height < min_px)
        throw std::invalid_argument(std::string(what) + " window must be at least " + std::to_string(min_px)
                                    + " x " + std::to_string(min_px) + " pixels, got "
                                    + std::to_string(window.width) + " x " + std::to_string(window.height));
    if (window.stride_px < window.width)
        throw std::invalid_argument(std::string(what) + " window stride " + std::to_string(window.stride_px)
                                    + " px is less than its width " + std::to_string(window.width));
}

BorderLevel windowBorderLevel(const ImageView16 &w)
{
    // On the stack for the usual window sizes (the border of 15 x 15 is 56 pixels).
    constexpr std::size_t kStackBorder = 512;
    std::array<int, kStackBorder> stack_border;
    std::vector<int> heap_border;
    const auto count = static_cast<std::size_t>(2 * (w.width + w.height) - 4);
    int *border = stack_border.data();
    if (count > kStackBorder) {
        heap_border.resize(count);
        border = heap_border.data();
    }
    int *out = border;
    for (int c = 0; c < w.width; ++c) {
        *out++ = w.at(c, 0);
        *out++ = w.at(c, w.height - 1);
    }
    for (int r = 1; r < w.height - 1; ++r) {
        *out++ = w.at(0, r);
        *out++ = w.at(w.width - 1, r);
    }
    BorderLevel level;
    level.background_adu = medianOf(border, out);
    // Deviations doubled so they stay integers; MAD -> sigma for Gaussian noise.
    const int twice_median = static_cast<int>(std::lround(2.0 * level.background_adu));
    for (int *v = border; v != out; ++v)
        *v = std::abs(2 * *v - twice_median);
    level.noise_adu = std::max(1.4826 * 0.5 * medianOf(border, out), 0.5);
    return level;
}

std::optional<ThresholdedSpot> findThresholdedSpot(const ImageView16 &window, const CogOptions &options)
{
    requireWindow(window, 3, "centroid");
    checkCogOptions(options);

    const BorderLevel level = windowBorderLevel(window);
    const double background = level.background_adu;
    const double noise = level.noise_adu;
    ThresholdedSpot found;
    found.threshold_adu = background + options.threshold_sigma * noise;
    SpotMeasurement &spot = found.cog;
    spot.background_adu = background;
    spot.noise_adu = noise;

    // The spot is the 8-connected region above the threshold that holds the brightest
    // pixel: noise peaks elsewhere in the window do not pull the centroid.
    const PixelLocation peak = findBrightestPixel(window);
    if (peak.value <= found.threshold_adu)
        return std::nullopt;
    const int w = window.width;
    // Visited marks on the stack for windows up to 64 x 64 (no allocation per call).
    const auto window_px = static_cast<std::size_t>(w * window.height);
    std::array<char, 4096> stack_visited;
    std::vector<char> heap_visited;
    char *visited = stack_visited.data();
    if (window_px > stack_visited.size()) {
        heap_visited.resize(window_px);
        visited = heap_visited.data();
    }
    std::fill(visited, visited + window_px, 0);
    std::vector<int> &stack = found.pixel_indices;  // grows into the list of spot pixels
    stack.reserve(static_cast<std::size_t>(w * window.height));
    stack.push_back((peak.y - window.origin_y) * w + (peak.x - window.origin_x));
    visited[static_cast<std::size_t>(stack.back())] = 1;
    double sum_x = 0.0;
    double sum_y = 0.0;
    for (std::size_t next = 0; next < stack.size(); ++next) {
        const int r = stack[next] / w;
        const int c = stack[next] - r * w;
        const std::uint16_t raw = window.at(c, r);
        const double signal = raw - background;
        spot.energy_adu += signal;
        sum_x += signal * c;
        sum_y += signal * r;
        spot.peak_adu = std::max(spot.peak_adu, signal);
        spot.saturated = spot.saturated || raw >= options.saturation_adu;
        if (c == 0 || r == 0 || c == w - 1 || r == window.height - 1)
            spot.flags |= kSpotTouchesEdge;
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                const int nc = c + dc;
                const int nr = r + dr;
                if (nc < 0 || nr < 0 || nc >= w || nr >= window.height)
                    continue;
                char &seen = visited[static_cast<std::size_t>(nr * w + nc)];
                if (!seen && window.at(nc, nr) > found.threshold_adu) {
                    seen = 1;
                    stack.push_back(nr * w + nc);
                }
            }
        }
    }
    spot.pixel_count = static_cast<int>(stack.size());
    if (spot.saturated)
        spot.flags |= kSpotSaturated;
    const double cx = sum_x / spot.energy_adu;
    const double cy = sum_y / spot.energy_adu;
    spot.x_px = window.origin_x + cx;
    spot.y_px = window.origin_y + cy;

    // Each pixel's variance: border noise plus its own shot noise; propagated through
    // the weighted mean (d x / d I_k = (x_k - x) / E).
    double var_sum = 0.0;
    double var_x = 0.0;
    double var_y = 0.0;
    for (const int index : stack) {
        const int r = index / w;
        const int c = index - r * w;
        const double dx = c - cx;
        const double dy = r - cy;
        const double var = noise * noise + std::max(window.at(c, r) - background, 0.0) / options.gain_e_per_adu;
        var_sum += var;
        var_x += dx * dx * var;
        var_y += dy * dy * var;
    }
    spot.sigma_x_px = std::sqrt(var_x) / spot.energy_adu;
    spot.sigma_y_px = std::sqrt(var_y) / spot.energy_adu;
    spot.snr = spot.energy_adu / std::sqrt(var_sum);
    if (spot.snr < options.min_snr)
        return std::nullopt;
    return found;
}

std::optional<SpotMeasurement> centroidThresholdedCog(const ImageView16 &window, const CogOptions &options)
{
    auto found = findThresholdedSpot(window, options);
    if (!found)
        return std::nullopt;
    return found->cog;
}

PixelLocation findBrightestPixel(const ImageView16 &image)
{
    if (image.empty())
        throw std::invalid_argument("cannot search an empty image for its brightest pixel");
    PixelLocation best{image.origin_x, image.origin_y, image.at(0, 0)};
    for (int r = 0; r < image.height; ++r) {
        const std::uint16_t *row = image.pixels + static_cast<std::ptrdiff_t>(r) * image.stride_px;
        // The row's maximum first (a reduction the compiler vectorises), its position
        // only for a row that beats the best so far.
        std::uint16_t row_max = 0;
        for (int c = 0; c < image.width; ++c)
            row_max = std::max(row_max, row[c]);
        if (row_max > best.value)
            best = {image.origin_x + static_cast<int>(std::find(row, row + image.width, row_max) - row),
                    image.origin_y + r, row_max};
    }
    return best;
}

} // namespace starbench
