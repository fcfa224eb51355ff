#pragma once

#include "core/plan/plan.h"

#include <cstdint>
#include <random>
#include <vector>

namespace starbench {

// A uniform double in [0, 1) from the 53 high bits of one engine output. Unlike
// std::uniform_real_distribution (whose algorithm is the library's choice), the same
// engine state gives the same number on every platform.
double uniformUnit(std::mt19937_64 &engine);
// lo + (hi - lo) * uniformUnit(engine): in [lo, hi) up to rounding.
double uniformIn(std::mt19937_64 &engine, double lo, double hi);

// The seed of one part of a plan: the plan's seed mixed with the part (splitmix64), so
// the parts of an acceptance plan draw unrelated positions and each equals the plan
// of that procedure alone.
std::uint64_t partSeed(std::uint64_t seed, Procedure part);

struct SpotPixel {
    double x_px = 0.0;
    double y_px = 0.0;
};

// An axis-aligned region of the detector in pixel coordinates (pixel centres are
// integers, so the whole detector is [-0.5, width - 0.5) x [-0.5, height - 0.5)).
struct PixelBox {
    double min_x_px = 0.0;
    double max_x_px = 0.0;
    double min_y_px = 0.0;
    double max_y_px = 0.0;

    double widthPx() const { return max_x_px - min_x_px; }
    double heightPx() const { return max_y_px - min_y_px; }
    bool contains(const SpotPixel &p) const
    {
        return p.x_px >= min_x_px && p.x_px <= max_x_px && p.y_px >= min_y_px && p.y_px <= max_y_px;
    }
};

// The central `fraction` of the detector: centred on the detector's centre, `fraction`
// of its width and of its height. fraction = 1 is the whole detector.
PixelBox centralRegion(int width_px, int height_px, double fraction);

// `count` points uniformly over `box`, x then y drawn for each point.
std::vector<SpotPixel> uniformPoints(std::mt19937_64 &engine, const PixelBox &box, int count);

// The near-square jittered grid of `count` cells over a box of the given size: rows =
// round(sqrt(count * height / width)) (at least 1, at most count), the cells of a row
// share its height and split its width equally, the first count % rows rows holding one
// cell more. Returns the number of cells of each row, top row first; they sum to count.
std::vector<int> jitteredGridColumnsPerRow(int count, double width_px, double height_px);

// One uniform point in each cell of that grid, row by row, left to right.
std::vector<SpotPixel> jitteredGridPoints(std::mt19937_64 &engine, const PixelBox &box, int count);

} // namespace starbench
