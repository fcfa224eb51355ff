#pragma once

#include "core/imageio/image16.h"

#include <filesystem>
#include <span>

namespace starbench {

// Turns a file's samples (already with FITS BZERO/BSCALE applied) into the pixels of
// `image`, by the one rule every reader shares:
//  - all samples integers in [0, 65535]: copied exactly (offset 0, scale 1);
//  - otherwise (negative, above 65535 or fractional, e.g. float FITS or 32-bit data):
//    [min, max] is mapped linearly onto [0, 65535] and rounded; value_offset = min and
//    value_scale = (max - min) / 65535 record the map (a constant image gives pixels 0,
//    scale 1);
//  - a NaN or infinite sample throws ImageFileError (kInvalidValues) naming its pixel.
// `samples` holds width * height values, row-major.
void convertSamplesTo16Bit(std::span<const double> samples, const std::filesystem::path &path, Image16 &image);

} // namespace starbench
