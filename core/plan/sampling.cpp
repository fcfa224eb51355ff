#include "core/plan/sampling.h"

#include <algorithm>
#include <cmath>

namespace starbench {

double uniformUnit(std::mt19937_64 &engine)
{
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(engine() >> 11) * kTwoToMinus53;
}

double uniformIn(std::mt19937_64 &engine, double lo, double hi)
{
    return lo + (hi - lo) * uniformUnit(engine);
}

std::uint64_t partSeed(std::uint64_t seed, Procedure part)
{
    // splitmix64 of the seed offset by the part: a bijection per part, well mixed.
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(part) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

PixelBox centralRegion(int width_px, int height_px, double fraction)
{
    const double centre_x = 0.5 * (width_px - 1);
    const double centre_y = 0.5 * (height_px - 1);
    const double half_w = 0.5 * fraction * width_px;
    const double half_h = 0.5 * fraction * height_px;
    return {centre_x - half_w, centre_x + half_w, centre_y - half_h, centre_y + half_h};
}

std::vector<SpotPixel> uniformPoints(std::mt19937_64 &engine, const PixelBox &box, int count)
{
    std::vector<SpotPixel> points;
    points.reserve(static_cast<std::size_t>(std::max(count, 0)));
    for (int i = 0; i < count; ++i) {
        SpotPixel p;
        p.x_px = uniformIn(engine, box.min_x_px, box.max_x_px);
        p.y_px = uniformIn(engine, box.min_y_px, box.max_y_px);
        points.push_back(p);
    }
    return points;
}

std::vector<int> jitteredGridColumnsPerRow(int count, double width_px, double height_px)
{
    if (count < 1)
        return {};
    const double ideal_rows = std::sqrt(static_cast<double>(count) * height_px / width_px);
    const int rows = std::clamp(static_cast<int>(std::lround(ideal_rows)), 1, count);
    std::vector<int> columns(static_cast<std::size_t>(rows), count / rows);
    for (int r = 0; r < count % rows; ++r)
        ++columns[static_cast<std::size_t>(r)];
    return columns;
}

std::vector<SpotPixel> jitteredGridPoints(std::mt19937_64 &engine, const PixelBox &box, int count)
{
    const std::vector<int> columns = jitteredGridColumnsPerRow(count, box.widthPx(), box.heightPx());
    const double row_height = box.heightPx() / static_cast<double>(columns.size());
    std::vector<SpotPixel> points;
    points.reserve(static_cast<std::size_t>(std::max(count, 0)));
    for (std::size_t r = 0; r < columns.size(); ++r) {
        const double cell_width = box.widthPx() / columns[r];
        const double y0 = box.min_y_px + static_cast<double>(r) * row_height;
        for (int c = 0; c < columns[r]; ++c) {
            SpotPixel p;
            p.x_px = uniformIn(engine, box.min_x_px + c * cell_width, box.min_x_px + (c + 1) * cell_width);
            p.y_px = uniformIn(engine, y0, y0 + row_height);
            points.push_back(p);
        }
    }
    return points;
}

} // namespace starbench
