#include "core/spots/frame_scan.h"

#include <algorithm>

namespace starbench {
namespace {

// The p-quantile of integer samples as a continuous value: an integer v that holds the
// ranks [L, L + E) stands for the interval [v - 0.5, v + 0.5), filled uniformly.
double interpolatedQuantile(std::vector<int> &samples, double p)
{
    const double rank = p * static_cast<double>(samples.size());
    auto nth = samples.begin() + std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(rank),
                                                          static_cast<std::ptrdiff_t>(samples.size()) - 1);
    std::nth_element(samples.begin(), nth, samples.end());
    const int v = *nth;
    std::ptrdiff_t below = 0;
    std::ptrdiff_t equal = 0;
    for (const int s : samples) {
        below += s < v ? 1 : 0;
        equal += s == v ? 1 : 0;
    }
    return v - 0.5 + (rank - static_cast<double>(below)) / static_cast<double>(equal);
}

inline int corrected(const std::uint16_t *raw_row, const std::uint16_t *dark_row, int col)
{
    return dark_row ? raw_row[col] - dark_row[col] + kDarkPedestalAdu : raw_row[col];
}

// A horizontal run of candidate pixels [begin, end) in one row, with its statistics.
struct Run {
    int row = 0;
    int begin = 0;
    int end = 0;
    int parent = 0;  // union-find
    int peak_col = 0;
    int peak_value = -1;
    std::uint16_t max_raw = 0;
};

int findRoot(std::vector<Run> &runs, int i)
{
    while (runs[static_cast<std::size_t>(i)].parent != i) {
        Run &run = runs[static_cast<std::size_t>(i)];
        run.parent = runs[static_cast<std::size_t>(run.parent)].parent;  // path halving
        i = run.parent;
    }
    return i;
}

// Appends the runs of one row's candidate pixels in [begin, end).
void collectRuns(int row, const std::uint16_t *raw, const std::uint16_t *dark, const std::uint8_t *mask,
                 int threshold, int begin, int end, std::vector<Run> &runs)
{
    for (int c = begin; c < end; ++c) {
        const int v = corrected(raw, dark, c);
        if (v <= threshold || (mask && mask[c]))
            continue;
        // Extend the previous run when it ends right here (runs may cross block edges).
        if (!runs.empty() && runs.back().row == row && runs.back().end == c) {
            Run &run = runs.back();
            run.end = c + 1;
            if (v > run.peak_value) {
                run.peak_value = v;
                run.peak_col = c;
            }
            run.max_raw = std::max(run.max_raw, raw[c]);
        } else {
            const int index = static_cast<int>(runs.size());
            runs.push_back({row, c, c + 1, index, c, v, raw[c]});
        }
    }
}

// The scan's block of pixels: every block but a row's last is this wide.
constexpr int kBlock = 64;

// Whether a whole block has a pixel above the threshold. The trip count is a constant, so
// that the compiler vectorises the loop at -O2 as well as at -O3: GCC's -O2 cost model
// vectorises only loops that need no scalar remainder.
bool blockAbove(const std::uint16_t *raw, std::uint16_t threshold)
{
    unsigned any = 0;
    for (int c = 0; c < kBlock; ++c)
        any |= static_cast<unsigned>(raw[c] > threshold);
    return any != 0;
}

bool blockAboveDark(const std::uint16_t *raw, const std::uint16_t *dark, int threshold)
{
    unsigned any = 0;
    for (int c = 0; c < kBlock; ++c)
        any |= static_cast<unsigned>(raw[c] - dark[c] + kDarkPedestalAdu > threshold);
    return any != 0;
}

// A row's last block, narrower than kBlock.
bool partialBlockAbove(const std::uint16_t *raw, const std::uint16_t *dark, int width, int threshold)
{
    for (int c = 0; c < width; ++c)
        if ((dark ? raw[c] - dark[c] + kDarkPedestalAdu : raw[c]) > threshold)
            return true;
    return false;
}

} // namespace

FrameLevel sampleFrameLevel(const ImageView16 &frame, const ImageView16 *dark, const std::uint8_t *mask,
                            int step_px)
{
    std::vector<int> samples;
    samples.reserve(static_cast<std::size_t>((frame.width / step_px + 1) * (frame.height / step_px + 1)));
    for (int r = step_px / 2; r < frame.height; r += step_px) {
        const std::uint16_t *raw = frame.pixels + static_cast<std::ptrdiff_t>(r) * frame.stride_px;
        const std::uint16_t *dark_row = dark ? dark->pixels + static_cast<std::ptrdiff_t>(r) * dark->stride_px : nullptr;
        const std::uint8_t *mask_row = mask ? mask + static_cast<std::ptrdiff_t>(r) * frame.width : nullptr;
        for (int c = step_px / 2; c < frame.width; c += step_px)
            if (!mask_row || !mask_row[c])
                samples.push_back(corrected(raw, dark_row, c));
    }
    FrameLevel level;
    level.samples = static_cast<int>(samples.size());
    if (samples.empty())
        return level;
    level.background_adu = interpolatedQuantile(samples, 0.5);
    // Half the 15.87 % .. 84.13 % spread is sigma for Gaussian noise; stars, hot pixels
    // and cosmic rays in the sample move it far less than they would a standard deviation.
    const double low = interpolatedQuantile(samples, 0.158655);
    const double high = interpolatedQuantile(samples, 0.841345);
    level.noise_adu = std::max(0.5 * (high - low), 0.3);
    return level;
}

CandidateScan scanCandidates(const ImageView16 &frame, const ImageView16 *dark, const std::uint8_t *mask,
                             int threshold_adu)
{
    CandidateScan scan;
    std::vector<Run> runs;
    // Without a dark frame the compare runs on the raw uint16 values; a threshold at or
    // above the uint16 range leaves nothing to find.
    if (!dark && threshold_adu >= 65535)
        return scan;
    const auto raw_threshold = static_cast<std::uint16_t>(std::clamp(threshold_adu, 0, 65535));
    std::size_t previous_begin = 0;  // runs of the previous row: [previous_begin, previous_end)
    std::size_t previous_end = 0;
    for (int r = 0; r < frame.height; ++r) {
        const std::uint16_t *raw = frame.pixels + static_cast<std::ptrdiff_t>(r) * frame.stride_px;
        const std::uint16_t *dark_row = dark ? dark->pixels + static_cast<std::ptrdiff_t>(r) * dark->stride_px : nullptr;
        const std::uint8_t *mask_row = mask ? mask + static_cast<std::ptrdiff_t>(r) * frame.width : nullptr;
        const std::size_t row_begin = runs.size();
        for (int begin = 0; begin < frame.width; begin += kBlock) {
            const int end = std::min(begin + kBlock, frame.width);
            // The hot loop: an OR of compares over a block, vectorised.
            bool any = false;
            if (end - begin < kBlock)
                any = partialBlockAbove(raw + begin, dark_row ? dark_row + begin : nullptr, end - begin, threshold_adu);
            else if (dark_row)
                any = blockAboveDark(raw + begin, dark_row + begin, threshold_adu);
            else
                any = blockAbove(raw + begin, raw_threshold);
            if (any)
                collectRuns(r, raw, dark_row, mask_row, threshold_adu, begin, end, runs);
        }
        // 8-connected union with the previous row's runs (both lists are sorted by column).
        std::size_t p = previous_begin;
        for (std::size_t i = row_begin; i < runs.size(); ++i) {
            while (p < previous_end && runs[p].end < runs[i].begin)
                ++p;
            for (std::size_t q = p; q < previous_end && runs[q].begin <= runs[i].end; ++q) {
                const int a = findRoot(runs, static_cast<int>(i));
                const int b = findRoot(runs, static_cast<int>(q));
                if (a != b)
                    runs[static_cast<std::size_t>(std::max(a, b))].parent = std::min(a, b);
            }
        }
        previous_begin = row_begin;
        previous_end = runs.size();
    }

    // Gather each root's statistics (roots are the lowest run index of a component).
    std::vector<int> component_of(runs.size(), -1);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const Run &run = runs[i];
        const auto root = static_cast<std::size_t>(findRoot(runs, static_cast<int>(i)));
        if (component_of[root] < 0) {
            component_of[root] = static_cast<int>(scan.components.size());
            scan.components.push_back({});
        }
        CandidateComponent &comp = scan.components[static_cast<std::size_t>(component_of[root])];
        comp.area_px += run.end - run.begin;
        scan.candidate_pixels += run.end - run.begin;
        if (run.peak_value > comp.peak_value) {
            comp.peak_value = run.peak_value;
            comp.peak_col = run.peak_col;
            comp.peak_row = run.row;
        }
        comp.max_raw = std::max(comp.max_raw, run.max_raw);
    }
    return scan;
}

} // namespace starbench
