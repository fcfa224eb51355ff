#include "ui/liveview/display_levels.h"

#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

constexpr double kMadToSigma = 1.4826;
constexpr double kBlackSigmas = 2.0;

// The value below which half of `total` counts lie (the lower median for an even count).
std::uint16_t medianOf(const std::uint32_t *counts, std::size_t size, std::uint64_t total)
{
    const std::uint64_t half = (total + 1) / 2;
    std::uint64_t seen = 0;
    for (std::size_t v = 0; v < size; ++v) {
        seen += counts[v];
        if (seen >= half)
            return static_cast<std::uint16_t>(v);
    }
    return 65535;
}

} // namespace

FrameHistogram histogramOf(const std::uint16_t *pixels, int width, int height, int step, std::uint16_t frame_max_adu,
                           std::vector<std::uint32_t> &scratch)
{
    FrameHistogram h;
    if (pixels == nullptr || width <= 0 || height <= 0)
        return h;
    step = std::max(step, 1);
    scratch.assign(2 * 65536, 0);
    std::uint16_t lo = 65535;
    std::uint16_t hi = 0;
    for (int r = 0; r < height; r += step) {
        const std::uint16_t *row = pixels + static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
        for (int c = 0; c < width; c += step) {
            const std::uint16_t v = row[c];
            ++scratch[v];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            ++h.samples;
        }
    }
    h.lo_adu = lo;
    h.hi_adu = std::max(hi, frame_max_adu);
    h.median_adu = medianOf(scratch.data(), 65536, h.samples);

    // The MAD: the median of |v - median|, from the same counts folded about the median
    // into the scratch's second half (no allocation per frame).
    std::fill(scratch.begin() + 65536, scratch.end(), 0u);
    std::uint32_t *deviations = scratch.data() + 65536;
    for (int v = lo; v <= hi; ++v)
        deviations[std::abs(v - h.median_adu)] += scratch[static_cast<std::size_t>(v)];
    h.mad_adu = medianOf(deviations, 65536, h.samples);

    const double span = static_cast<double>(h.hi_adu) - h.lo_adu + 1.0;
    h.bin_width_adu = std::max(1.0, span / FrameHistogram::kBins);
    for (int v = lo; v <= hi; ++v) {
        const auto bin = std::min(FrameHistogram::kBins - 1, static_cast<int>((v - lo) / h.bin_width_adu));
        h.counts[static_cast<std::size_t>(bin)] += scratch[static_cast<std::size_t>(v)];
    }
    return h;
}

DisplayLevels autoStretch(const FrameHistogram &histogram, double k)
{
    const double sigma = std::max(1.0, kMadToSigma * histogram.mad_adu);
    const double black = std::clamp(histogram.median_adu - kBlackSigmas * sigma, 0.0, 65534.0);
    const double white = std::clamp(histogram.median_adu + k * sigma, black + 1.0, 65535.0);
    return {static_cast<std::uint16_t>(std::lround(black)), static_cast<std::uint16_t>(std::lround(white))};
}

DisplayLevels levelsFor(const LevelsChoice &choice, const FrameHistogram &histogram, std::uint16_t lo_adu,
                        std::uint16_t hi_adu)
{
    switch (choice.mode) {
    case LevelsMode::Auto:
        return autoStretch(histogram, choice.auto_k);
    case LevelsMode::Manual: {
        const std::uint16_t black = std::min<std::uint16_t>(choice.black_adu, 65534);
        return {black, std::max<std::uint16_t>(choice.white_adu, static_cast<std::uint16_t>(black + 1))};
    }
    case LevelsMode::Full:
        break;
    }
    return {lo_adu, std::max<std::uint16_t>(hi_adu, static_cast<std::uint16_t>(std::min(65535, lo_adu + 1)))};
}

} // namespace starbench::ui
