#pragma once

#include "core/imageio/image16.h"

#include <filesystem>
#include <vector>

namespace starbench {

// Reads a PNG or TIFF with OpenCV imgcodecs (IMREAD_UNCHANGED, so 16-bit stays 16-bit),
// one Image16 per page (PNG: one; a multi-page TIFF: each page, frame_index = page).
// 8- and 16-bit unsigned samples are copied exactly; other depths (signed, 32-bit,
// float) go through convertSamplesTo16Bit's rule. Colour images (more than one
// channel, alpha included) are rejected rather than converted: a weighted grey of a
// star image would change the centroid's noise model. Throws ImageFileError.
std::vector<Image16> readWithOpenCv(const std::filesystem::path &path);

} // namespace starbench
