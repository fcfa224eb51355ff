#include "hal/sim/alias_table.h"

#include <limits>
#include <numeric>
#include <stdexcept>

namespace starbench::hal::sim {

AliasTable::AliasTable(std::vector<std::uint16_t> values, const std::vector<double> &weights)
    : values_(std::move(values)), size_(values_.size())
{
    const std::size_t n = values_.size();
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
    threshold_.assign(n, 0);
    alias_.assign(n, 0);
    constexpr std::uint64_t kAlways = 1ull << 32;
    auto to_threshold = [](double p) {
        return p >= 1.0 ? kAlways : static_cast<std::uint64_t>(p * 4294967296.0);
    };
    while (!small.empty() && !large.empty()) {
        const std::size_t s = small.back();
        small.pop_back();
        const std::size_t l = large.back();
        threshold_[s] = to_threshold(scaled[s]);
        alias_[s] = static_cast<std::uint32_t>(l);
        scaled[l] -= 1.0 - scaled[s];
        if (scaled[l] < 1.0) {
            large.pop_back();
            small.push_back(l);
        }
    }
    for (std::size_t i : large) {
        threshold_[i] = kAlways;
        alias_[i] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t i : small) {  // rounding leftovers: keep themselves
        threshold_[i] = kAlways;
        alias_[i] = static_cast<std::uint32_t>(i);
    }
}

} // namespace starbench::hal::sim
