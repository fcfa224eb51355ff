#pragma once

#include <cstdint>

namespace starbench {

// A read-only view of 16-bit pixels in detector coordinates. The centre of the first
// pixel of the full detector is (0, 0); origin_x/origin_y place a window inside it.
struct ImageView16 {
    const std::uint16_t *pixels = nullptr;
    int width = 0;
    int height = 0;
    int stride_px = 0;  // pixels from one row to the next
    int origin_x = 0;   // detector column of pixels[0]
    int origin_y = 0;   // detector row of pixels[0]

    bool empty() const { return pixels == nullptr || width <= 0 || height <= 0; }
    std::uint16_t at(int col, int row) const { return pixels[row * stride_px + col]; }
};

} // namespace starbench
