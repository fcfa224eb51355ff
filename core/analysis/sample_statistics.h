#pragma once

#include <cmath>
#include <cstddef>
#include <functional>

namespace starbench {

// The sample standard deviation (n - 1) of `value_of(v)` over `values` (at least 2), in
// two passes, the mean first: stable for centroids near 2000 px that vary by thousandths
// of a pixel, where the one-pass sum of squares loses every digit.
template <typename Range, typename Projection = std::identity>
double sampleStdDev(const Range &values, Projection value_of = {})
{
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto &v : values) {
        sum += static_cast<double>(std::invoke(value_of, v));
        ++n;
    }
    const double mean = sum / static_cast<double>(n);
    double sum_sq = 0.0;
    for (const auto &v : values) {
        const double d = static_cast<double>(std::invoke(value_of, v)) - mean;
        sum_sq += d * d;
    }
    return std::sqrt(sum_sq / static_cast<double>(n - 1));
}

} // namespace starbench
