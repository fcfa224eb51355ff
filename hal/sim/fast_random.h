#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace starbench::hal::sim {

// SplitMix64: spreads a seed (or a seed mixed with an index) over 64 bits.
constexpr std::uint64_t splitMix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// xoshiro256++ (Blackman and Vigna): a fast generator with 256 bits of state, for the
// per-pixel noise of the simulated detector. Satisfies UniformRandomBitGenerator, so the
// standard distributions accept it; the same seed gives the same sequence everywhere.
class Xoshiro256pp {
public:
    using result_type = std::uint64_t;

    explicit Xoshiro256pp(std::uint64_t seed)
    {
        for (auto &word : s_) {
            seed = splitMix64(seed);
            word = seed;
        }
    }
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

    result_type operator()()
    {
        const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

// A deviate of zero mean and unit variance that is a pure function of (seed, index):
// the fixed pattern of a pixel (PRNU, DSNU) without storing a map of the detector. The
// sum of four uniforms (Irwin-Hall), near enough to normal for a fixed pattern (its
// tails stop at 3.5 sigma) and a few nanoseconds a pixel.
inline double hashedDeviate(std::uint64_t seed, std::uint64_t index)
{
    const std::uint64_t h = splitMix64(seed ^ splitMix64(index));
    const double sum = static_cast<double>(h & 0xFFFF) + static_cast<double>((h >> 16) & 0xFFFF)
                       + static_cast<double>((h >> 32) & 0xFFFF) + static_cast<double>(h >> 48);
    // Four uniforms on [0, 65535]: mean 2 * 65535, variance 4 * 65536^2 / 12.
    return (sum - 2.0 * 65535.0) / (65536.0 / std::sqrt(3.0));
}

} // namespace starbench::hal::sim
