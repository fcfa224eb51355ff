#pragma once

#include "core/imageio/image16.h"

#include <filesystem>
#include <vector>

namespace starbench {

// Reads the first image HDU with data of a FITS file (the primary array, or the first
// IMAGE extension when the primary is empty) with cfitsio. NAXIS = 2 is one frame;
// NAXIS = 3 is a cube of NAXIS3 frames of NAXIS1 x NAXIS2. BZERO/BSCALE are applied
// (BITPIX 16 with BZERO 32768 is unsigned 16-bit); the samples then become pixels by
// convertSamplesTo16Bit's rule (exact for 8- and 16-bit data). Row 0 is the first
// stored row (FITS y = 1). Throws ImageFileError naming the file and the problem.
std::vector<Image16> readFitsFrames(const std::filesystem::path &path);
int fitsFrameCount(const std::filesystem::path &path);
// One frame of a cube; throws ImageFileError (kWrongDimensions) when there is no such frame.
Image16 readFitsFrame(const std::filesystem::path &path, int frame_index);

} // namespace starbench
