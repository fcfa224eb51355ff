#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace starbench::ui {

// The frame's values as the histogram under the live view shows them, and the figures the
// auto-stretch takes from them. The statistics come from every `step`-th pixel of every
// `step`-th row (a 2048 x 2048 frame: 262144 samples at step 4), enough for the
// background's median and spread at a fraction of a full pass.
struct FrameHistogram {
    static constexpr int kBins = 128;
    std::array<std::uint32_t, kBins> counts{};  // bin i: lo + i * bin_width_adu ..
    std::uint16_t lo_adu = 0;    // the lowest sample
    std::uint16_t hi_adu = 0;    // the highest value: the highest sample or the given frame maximum
    double bin_width_adu = 1.0;
    std::uint16_t median_adu = 0;
    double mad_adu = 0.0;        // median absolute deviation from the median
    std::uint64_t samples = 0;
};

// `frame_max_adu`: the frame's true maximum when known (the reduced preview holds it), so
// the histogram reaches the star's peak that the sampling may miss. Not thread-safe
// (`scratch` holds the count tables of the values and of their deviations between calls).
FrameHistogram histogramOf(const std::uint16_t *pixels, int width, int height, int step, std::uint16_t frame_max_adu,
                           std::vector<std::uint32_t> &scratch);

// How the live view maps values to display levels: the frame's own lowest and highest
// values (Full), the auto-stretch of the background statistics (Auto), or black and
// white points the operator set (Manual).
enum class LevelsMode { Full, Auto, Manual };

struct LevelsChoice {
    LevelsMode mode = LevelsMode::Full;
    double auto_k = 10.0;           // Auto: white = median + k * sigma
    std::uint16_t black_adu = 0;    // Manual
    std::uint16_t white_adu = 65535;
};

struct DisplayLevels {
    std::uint16_t black_adu = 0;    // level 0 at and below
    std::uint16_t white_adu = 65535;  // level 255 at and above; always above black
};

// The auto-stretch: with sigma = 1.4826 MAD (the standard deviation of Gaussian noise),
// black = median - 2 sigma and white = median + k sigma, clamped to 0..65535, white at
// least black + 1. So the background's noise spans the lower part of the display and a
// star k sigma above it is white.
DisplayLevels autoStretch(const FrameHistogram &histogram, double k);

// The levels a choice gives for a frame whose lowest and highest values are lo and hi.
DisplayLevels levelsFor(const LevelsChoice &choice, const FrameHistogram &histogram, std::uint16_t lo_adu,
                        std::uint16_t hi_adu);

} // namespace starbench::ui
