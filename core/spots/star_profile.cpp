#include "core/spots/star_profile.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace starbench {
namespace {

constexpr int kSubPixels = 4;  // per pixel side, for the enclosed-flux curve

// Where the profile crosses `level` between samples i and j (adjacent), by linear interpolation.
double crossing(const std::vector<double> &v, std::size_t i, std::size_t j, double level)
{
    const double t = (level - v[i]) / (v[j] - v[i]);
    return static_cast<double>(i) + t * (static_cast<double>(j) - static_cast<double>(i));
}

} // namespace

double fullWidthAtHalfMaximum(const std::vector<double> &values)
{
    if (values.size() < 3)
        return 0.0;
    const auto peak_it = std::max_element(values.begin(), values.end());
    const double half = *peak_it / 2.0;
    if (!(half > 0.0))
        return 0.0;
    const auto peak = static_cast<std::size_t>(peak_it - values.begin());
    std::size_t left = peak;
    while (left > 0 && values[left - 1] > half)
        --left;
    std::size_t right = peak;
    while (right + 1 < values.size() && values[right + 1] > half)
        ++right;
    if (left == 0 || right + 1 == values.size())
        return 0.0;  // the star is wider than the window
    return crossing(values, right, right + 1, half) - crossing(values, left - 1, left, half);
}

StarProfileMetrics measureStarProfile(const ImageView16 &window, double x_px, double y_px, double background_adu)
{
    StarProfileMetrics m;
    if (window.empty())
        return m;
    const int col = static_cast<int>(std::lround(x_px)) - window.origin_x;
    const int row = static_cast<int>(std::lround(y_px)) - window.origin_y;
    if (col < 0 || col >= window.width || row < 0 || row >= window.height)
        return m;

    std::vector<double> x_profile(static_cast<std::size_t>(window.width));
    std::vector<double> y_profile(static_cast<std::size_t>(window.height));
    for (int c = 0; c < window.width; ++c)
        x_profile[static_cast<std::size_t>(c)] = window.at(c, row) - background_adu;
    for (int r = 0; r < window.height; ++r)
        y_profile[static_cast<std::size_t>(r)] = window.at(col, r) - background_adu;

    // Enclosed flux: (distance, flux) of every sub-pixel, sorted by distance.
    std::vector<std::pair<double, double>> rings;
    rings.reserve(static_cast<std::size_t>(window.width * window.height * kSubPixels * kSubPixels));
    double total = 0.0;
    double peak = -1e300;
    for (int r = 0; r < window.height; ++r) {
        for (int c = 0; c < window.width; ++c) {
            const double value = window.at(c, r) - background_adu;
            peak = std::max(peak, value);
            const double share = value / (kSubPixels * kSubPixels);
            for (int sr = 0; sr < kSubPixels; ++sr) {
                for (int sc = 0; sc < kSubPixels; ++sc) {
                    const double dx = window.origin_x + c - 0.5 + (sc + 0.5) / kSubPixels - x_px;
                    const double dy = window.origin_y + r - 0.5 + (sr + 0.5) / kSubPixels - y_px;
                    rings.emplace_back(std::hypot(dx, dy), share);
                }
            }
            total += value;
        }
    }
    if (!(total > 0.0) || !(peak > 0.0))
        return m;
    std::sort(rings.begin(), rings.end());
    double enclosed = 0.0;
    double hfr = rings.back().first;
    for (std::size_t i = 0; i < rings.size(); ++i) {
        const double before = enclosed;
        enclosed += rings[i].second;
        if (enclosed >= total / 2.0) {
            const double r0 = i > 0 ? rings[i - 1].first : 0.0;
            const double t = rings[i].second > 0.0 ? (total / 2.0 - before) / rings[i].second : 1.0;
            hfr = r0 + std::clamp(t, 0.0, 1.0) * (rings[i].first - r0);
            break;
        }
    }
    m.valid = true;
    m.peak_adu = peak;
    m.fwhm_x_px = fullWidthAtHalfMaximum(x_profile);
    m.fwhm_y_px = fullWidthAtHalfMaximum(y_profile);
    m.fwhm_px = (m.fwhm_x_px + m.fwhm_y_px) / 2.0;
    m.hfd_px = 2.0 * hfr;
    return m;
}

} // namespace starbench
