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

    std::uint16_t sample(Xoshiro256pp &rng) const
    {
        const std::uint64_t u = rng();
        const auto column = static_cast<std::size_t>(((u >> 32) * size_) >> 32);
        const auto pick = static_cast<std::uint32_t>(u);
        return std::uint64_t{pick} < threshold_[column] ? values_[column] : values_[alias_[column]];
    }
    std::size_t size() const { return values_.size(); }

private:
    std::vector<std::uint16_t> values_;
    std::vector<std::uint64_t> threshold_;  // probability of keeping the column, in 1 / 2^32
    std::vector<std::uint32_t> alias_;
    std::uint64_t size_;
};

} // namespace starbench::hal::sim
