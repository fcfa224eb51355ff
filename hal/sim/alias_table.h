#pragma once

#include "hal/sim/fast_random.h"

#include <cstdint>
#include <vector>

namespace starbench::hal::sim {

// Walker's alias method: draws integer values with given probabilities in constant
// time from one 64-bit random number. The simulated detector draws every background
// pixel's ADU value from one such table of its exact noise distribution.
class AliasTable {
public:
    // values[i] occurs with probability proportional to weights[i] (weights >= 0, not all 0).
    AliasTable(std::vector<std::uint16_t> values, const std::vector<double> &weights);

    std::uint16_t sample(Xoshiro256pp &rng) const { return sampleFrom(rng()); }
    // The draw for one 64-bit uniform: its high half picks the column, its low half
    // decides between the column's own value and its alias. One load, no branch.
    std::uint16_t sampleFrom(std::uint64_t u) const
    {
        const auto column = static_cast<std::size_t>(((u >> 32) * size_) >> 32);
        const std::uint64_t entry = columns_[column];
        const bool keep = static_cast<std::uint32_t>(u) < (entry >> 32);
        return static_cast<std::uint16_t>(keep ? entry : entry >> 16);
    }
    std::size_t size() const { return size_; }

private:
    // Per column: threshold (probability of keeping the column, in 1 / 2^32) << 32 |
    // alias value << 16 | own value. A column that always keeps stores its own value as
    // its alias too, so that the 32-bit threshold's one missing count changes nothing.
    std::vector<std::uint64_t> columns_;
    std::uint64_t size_;
};

} // namespace starbench::hal::sim
