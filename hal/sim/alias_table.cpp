#include "hal/sim/alias_table.h"

#include <limits>
#include <numeric>
#include <stdexcept>

namespace starbench::hal::sim {

AliasTable::AliasTable(std::vector<std::uint16_t> values, const std::vector<double> &weights)
    : size_(values.size())
{
    const std::size_t n = values.size();
    if (n == 0 || weights.size() != n)
        throw std::invalid_argument("alias table needs one weight per value, and at least one value");
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    if (!(total > 0.0))
        throw std::invalid_argument("alias table weights must not all be zero");

    // Vose's construction: columns scaled to mean 1, small ones topped up by large ones.
    std::vector<double> scaled(n);
    std::vector<std::size_t> small, large;
    for (std::size_t i = 0; i < n; ++i) {
        scaled[i] = weights[i] * static_cast<double>(n) / total;
        (scaled[i] < 1.0 ? small : large).push_back(i);
    }
    std::vector<std::uint64_t> threshold(n, 0);
    std::vector<std::size_t> alias(n, 0);
    constexpr std::uint64_t kAlways = 1ull << 32;
    auto to_threshold = [](double p) {
        return p >= 1.0 ? kAlways : static_cast<std::uint64_t>(p * 4294967296.0);
    };
    while (!small.empty() && !large.empty()) {
        const std::size_t s = small.back();
        small.pop_back();
        const std::size_t l = large.back();
        threshold[s] = to_threshold(scaled[s]);
        alias[s] = l;
        scaled[l] -= 1.0 - scaled[s];
        if (scaled[l] < 1.0) {
            large.pop_back();
            small.push_back(l);
        }
    }
    for (std::size_t i : large) {
        threshold[i] = kAlways;
        alias[i] = i;
    }
    for (std::size_t i : small) {  // rounding leftovers: keep themselves
        threshold[i] = kAlways;
        alias[i] = i;
    }
    columns_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t keep = threshold[i] >= kAlways ? kAlways - 1 : threshold[i];
        const std::uint16_t other = threshold[i] >= kAlways ? values[i] : values[alias[i]];
        columns_[i] = keep << 32 | std::uint64_t{other} << 16 | values[i];
    }
}

} // namespace starbench::hal::sim
