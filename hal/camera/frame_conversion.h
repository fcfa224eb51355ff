#pragma once

#include "hal/api/star_sensor.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace starbench::hal {

// A frame as a capture backend hands it over, before conversion: interleaved samples,
// BGR(A) order for colour, 16-bit samples in host byte order.
struct RawCameraFrame {
    const std::uint8_t *data = nullptr;
    int width = 0;
    int height = 0;
    std::size_t row_bytes = 0;
    int channels = 1;          // 1 (mono), 3 (BGR) or 4 (BGRA)
    int bytes_per_sample = 1;  // 1 or 2
};

// A frame converted to what the star sensor delivers: 16-bit mono, row major.
struct MonoFrame16 {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> pixels;
    int source_bits = 16;  // bits per sample the camera delivered: 8 or 16
};

// 16-bit mono is kept as it is. 8-bit samples are scaled by 257, so 0 reads 0 and 255
// reads 65535 (each ADU of the camera is 257 of the frame's). Colour becomes luma with
// the Rec. 601 weights (0.299 R + 0.587 G + 0.114 B, alpha ignored) before that.
// Throws std::invalid_argument for an empty frame or a layout it cannot convert.
MonoFrame16 toMono16(const RawCameraFrame &raw);

// The part of `window` on a width x height detector; nothing when no pixel is left.
std::optional<PixelWindow> clipWindow(const PixelWindow &window, int width_px, int height_px);

// The pixels of `region` (inside the frame) cut out of a full frame.
std::vector<std::uint16_t> cropPixels(const MonoFrame16 &frame, const PixelWindow &region);

} // namespace starbench::hal
