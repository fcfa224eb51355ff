#include "core/spots/window_centroid.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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

// Median and doubled-deviation median of n integer samples given as a histogram:
// count[i] samples of value lowest + i, i < bins. The same numbers as medianOf on the
// samples and then on |2 v - round(2 median)|, but by walking the histogram (a border's
// values span a few tens of ADU), without sorting. Returns {median, median deviation x 2}.
std::pair<double, double> histogramMedianAndDeviation(const std::uint16_t *count, int bins, int lowest, int n)
{
    const int lower_rank = (n - 1) / 2;  // 0-based ranks of the two middle samples
    const int upper_rank = n / 2;        // (the same one when n is odd)
    int seen = 0;
    int i = 0;
    while (seen + count[i] <= lower_rank)
        seen += count[i++];
    const int lower = i;
    while (seen + count[i] <= upper_rank)
        seen += count[i++];
    const int twice_median = lower + i;  // 2 (median - lowest), an integer
    // Deviations |2 i - twice_median| grow outwards from the median on both sides, so
    // merging the two walks visits them in order.
    int hi = (twice_median + 1) / 2;  // first bin with 2 i >= twice_median
    int lo = hi - 1;
    seen = 0;
    int lower_deviation = -1;
    for (;;) {
        const int deviation_lo = lo >= 0 ? twice_median - 2 * lo : INT_MAX;
        const int deviation_hi = hi < bins ? 2 * hi - twice_median : INT_MAX;
        const bool take_lo = deviation_lo < deviation_hi;
        const int deviation = take_lo ? deviation_lo : deviation_hi;
        const int samples = count[take_lo ? lo-- : hi++];
        if (lower_deviation < 0 && seen + samples > lower_rank)
            lower_deviation = deviation;
        if (seen + samples > upper_rank)
            return {lowest + 0.5 * twice_median, 0.5 * (lower_deviation + deviation)};
        seen += samples;
    }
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
    const int n = static_cast<int>(out - border);
    const auto [lowest, highest] = std::minmax_element(border, out);
    constexpr int kHistogramBins = 1024;
    if (*highest - *lowest < kHistogramBins) {
        std::array<std::uint16_t, kHistogramBins> histogram;
        const int bins = *highest - *lowest + 1;
        std::fill(histogram.begin(), histogram.begin() + bins, std::uint16_t{0});
        for (const int *v = border; v != out; ++v)
            ++histogram[static_cast<std::size_t>(*v - *lowest)];
        const auto [median, deviation] = histogramMedianAndDeviation(histogram.data(), bins, *lowest, n);
        level.background_adu = median;
        level.noise_adu = std::max(1.4826 * 0.5 * deviation, 0.5);
        return level;
    }
    // A border spanning more than 1024 ADU (a bright star across it): select instead.
    level.background_adu = medianOf(border, out);
    // Deviations doubled so they stay integers; MAD -> sigma for Gaussian noise.
    const int twice_median = static_cast<int>(std::lround(2.0 * level.background_adu));
    for (int *v = border; v != out; ++v)
        *v = std::abs(2 * *v - twice_median);
    level.noise_adu = std::max(1.4826 * 0.5 * medianOf(border, out), 0.5);
    return level;
}

std::optional<ThresholdedSpotSummary> measureThresholdedSpot(const ImageView16 &window, const CogOptions &options,
                                                             int *pixel_indices)
{
    requireWindow(window, 3, "centroid");
    checkCogOptions(options);

    const BorderLevel level = windowBorderLevel(window);
    const double background = level.background_adu;
    const double noise = level.noise_adu;
    ThresholdedSpotSummary found;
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
    const int h = window.height;
    // Marks of the pixels above the threshold (an integer pixel exceeds the threshold
    // exactly when it exceeds its floor), framed by a one-pixel ring of zeros so the
    // flood fill needs no bounds checks. A mark is cleared when its pixel is queued.
    const int padded_w = w + 2;
    const auto level_adu = static_cast<int>(std::floor(found.threshold_adu));
    ScratchBuffer<unsigned char, 66 * 66> above(static_cast<std::size_t>(padded_w * (h + 2)));
    std::fill(above.data(), above.data() + padded_w, 0);
    std::fill(above.data() + (h + 1) * padded_w, above.data() + (h + 2) * padded_w, 0);
    for (int r = 0; r < h; ++r) {
        const std::uint16_t *row = window.pixels + static_cast<std::ptrdiff_t>(r) * window.stride_px;
        unsigned char *marks = above.data() + (r + 1) * padded_w;
        marks[0] = 0;
        marks[w + 1] = 0;
        for (int c = 0; c < w; ++c)
            marks[c + 1] = row[c] > level_adu ? 1 : 0;
    }
    const std::ptrdiff_t neighbours[8] = {-padded_w - 1, -padded_w, -padded_w + 1, -1, 1,
                                          padded_w - 1,  padded_w,  padded_w + 1};
    // The queue of padded indices grows into the list of spot pixels. Sums are taken
    // about the peak pixel so the second moments do not cancel digits.
    const int peak_c = peak.x - window.origin_x;
    const int peak_r = peak.y - window.origin_y;
    int *queue = pixel_indices;
    int count = 0;
    queue[count++] = (peak_r + 1) * padded_w + peak_c + 1;
    above[static_cast<std::size_t>(queue[0])] = 0;
    double sum_s = 0.0, sum_sx = 0.0, sum_sy = 0.0, sum_sxx = 0.0, sum_syy = 0.0;
    double sum_x = 0.0, sum_y = 0.0, sum_xx = 0.0, sum_yy = 0.0;
    // Row of a padded index without an integer division: (p + 1/2) / padded_w is at least
    // 1 / (2 padded_w) from an integer, far more than the rounding error.
    const double inverse_padded_w = 1.0 / padded_w;
    for (int next = 0; next < count; ++next) {
        const int p = queue[next];
        const int r = static_cast<int>((p + 0.5) * inverse_padded_w) - 1;
        const int c = p - (r + 1) * padded_w - 1;
        queue[next] = r * w + c;  // read once: from here on it holds the window index
        const std::uint16_t raw = window.at(c, r);
        const double signal = raw - background;
        const double dx = c - peak_c;
        const double dy = r - peak_r;
        sum_s += signal;
        sum_sx += signal * dx;
        sum_sy += signal * dy;
        sum_sxx += signal * dx * dx;
        sum_syy += signal * dy * dy;
        sum_x += dx;
        sum_y += dy;
        sum_xx += dx * dx;
        sum_yy += dy * dy;
        spot.peak_adu = std::max(spot.peak_adu, signal);
        spot.saturated = spot.saturated || raw >= options.saturation_adu;
        if (c == 0 || r == 0 || c == w - 1 || r == h - 1)
            spot.flags |= kSpotTouchesEdge;
        for (const std::ptrdiff_t offset : neighbours) {
            unsigned char &mark = above[static_cast<std::size_t>(p + offset)];
            if (mark) {
                mark = 0;
                queue[count++] = p + static_cast<int>(offset);
            }
        }
    }
    spot.pixel_count = count;
    spot.energy_adu = sum_s;
    if (spot.saturated)
        spot.flags |= kSpotSaturated;
    const double ox = sum_sx / sum_s;  // centroid offset from the peak pixel
    const double oy = sum_sy / sum_s;
    spot.x_px = window.origin_x + peak_c + ox;
    spot.y_px = window.origin_y + peak_r + oy;
    const double moment_xx = std::max(sum_sxx - ox * sum_sx, 0.0);  // sum s (x - cx)^2
    const double moment_yy = std::max(sum_syy - oy * sum_sy, 0.0);
    found.radial_moment_px2 = (moment_xx + moment_yy) / sum_s;

    // Each pixel's variance is the border noise plus its own shot noise (every spot
    // pixel is above the background), propagated through the weighted mean
    // (d x / d I_k = (x_k - x) / E); the sums over the pixels are expanded about the
    // centroid from the moments gathered above.
    const double noise_var = noise * noise;
    const double n = count;
    const double spread_xx = std::max(sum_xx - 2.0 * ox * sum_x + n * ox * ox, 0.0);
    const double spread_yy = std::max(sum_yy - 2.0 * oy * sum_y + n * oy * oy, 0.0);
    const double var_x = noise_var * spread_xx + moment_xx / options.gain_e_per_adu;
    const double var_y = noise_var * spread_yy + moment_yy / options.gain_e_per_adu;
    const double var_sum = noise_var * n + sum_s / options.gain_e_per_adu;
    spot.sigma_x_px = std::sqrt(var_x) / spot.energy_adu;
    spot.sigma_y_px = std::sqrt(var_y) / spot.energy_adu;
    spot.snr = spot.energy_adu / std::sqrt(var_sum);
    if (spot.snr < options.min_snr)
        return std::nullopt;
    return found;
}

std::optional<ThresholdedSpot> findThresholdedSpot(const ImageView16 &window, const CogOptions &options)
{
    requireWindow(window, 3, "centroid");
    std::vector<int> indices(static_cast<std::size_t>(window.width * window.height));
    const auto summary = measureThresholdedSpot(window, options, indices.data());
    if (!summary)
        return std::nullopt;
    indices.resize(static_cast<std::size_t>(summary->cog.pixel_count));
    return ThresholdedSpot{summary->cog, std::move(indices), summary->threshold_adu};
}

std::optional<SpotMeasurement> centroidThresholdedCog(const ImageView16 &window, const CogOptions &options)
{
    requireWindow(window, 3, "centroid");
    ScratchBuffer<int, 64 * 64> indices(static_cast<std::size_t>(window.width * window.height));
    const auto summary = measureThresholdedSpot(window, options, indices.data());
    if (!summary)
        return std::nullopt;
    return summary->cog;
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
