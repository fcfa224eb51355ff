#pragma once

#include <cstddef>
#include <span>

namespace starbench {

// The centred sums of the least-squares line y = a + b x, in two passes (the means first,
// so series far from zero keep their digits): b = sxy / sxx through (mean_x, mean_y).
struct LineMoments {
    std::size_t n = 0;
    double mean_x = 0.0, mean_y = 0.0;
    double sxx = 0.0, sxy = 0.0;

    // The sum of squared residuals about the line through the means with this slope.
    double residualSumSquares(std::span<const double> x, std::span<const double> y, double slope) const
    {
        double ss = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double e = y[i] - mean_y - slope * (x[i] - mean_x);
            ss += e * e;
        }
        return ss;
    }
};

// x and y of the same length, at least one point.
inline LineMoments lineMoments(std::span<const double> x, std::span<const double> y)
{
    LineMoments m;
    m.n = x.size();
    for (std::size_t i = 0; i < m.n; ++i) {
        m.mean_x += x[i];
        m.mean_y += y[i];
    }
    m.mean_x /= static_cast<double>(m.n);
    m.mean_y /= static_cast<double>(m.n);
    for (std::size_t i = 0; i < m.n; ++i) {
        m.sxx += (x[i] - m.mean_x) * (x[i] - m.mean_x);
        m.sxy += (x[i] - m.mean_x) * (y[i] - m.mean_y);
    }
    return m;
}

} // namespace starbench
