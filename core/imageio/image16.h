#pragma once

#include "core/spots/image_view.h"

#include <cstdint>
#include <string>
#include <vector>

namespace starbench {

// An owning 16-bit greyscale image read from a file, row-major, row 0 first (the file's
// first stored row; no flip). Pixels that are a lossless copy of the file have
// value_offset 0 and value_scale 1; scaled ones map back to the file's values as
// file_value = value_offset + value_scale * pixel (docs/GEOMETRY.md, "Image files").
struct Image16 {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> pixels;
    int source_bits = 0;          // bits per sample in the file (8, 12 for a PGM of maxval 4095, 16, 32, 64)
    bool source_is_float = false; // samples were floating point in the file
    std::string source_path;
    int frame_index = 0;          // plane of a FITS cube or page of a TIFF; 0 otherwise
    double value_offset = 0.0;
    double value_scale = 1.0;

    bool isLosslessCopy() const { return value_offset == 0.0 && value_scale == 1.0; }
    std::uint16_t at(int col, int row) const { return pixels[std::size_t(row) * std::size_t(width) + col]; }
    // The whole image as a detector view (origin (0, 0)); valid while this image lives.
    ImageView16 view() const { return {pixels.data(), width, height, width, 0, 0}; }
};

} // namespace starbench
