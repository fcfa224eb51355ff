#pragma once

#include "core/imageio/image_limits.h"

#include <filesystem>
#include <vector>

namespace starbench {

// The image sizes a PNG or TIFF declares, read from its header bytes alone (OpenCV would
// allocate whatever a header says before it finds the data missing).
//  - PNG: the IHDR chunk (width, height, bit depth, colour type); deflate's 1032:1 bound.
//  - TIFF (classic and BigTIFF, either byte order): every page of the IFD chain, with
//    ImageWidth, ImageLength, BitsPerSample, SamplesPerPixel and Compression; a page
//    stored uncompressed must fit in the file, LZW (at most 4096:1), Deflate (1032:1) and
//    PackBits (64:1) pages within their codec's bound; other codecs have the pixel limits only.
// Throws ImageFileError (kUnreadable) when the header cannot be read or is inconsistent
// (an IFD outside the file, a loop in the chain, more than kMaxTiffPages pages).
DeclaredImage readPngHeader(const std::filesystem::path &path);
std::vector<DeclaredImage> readTiffPages(const std::filesystem::path &path);

inline constexpr int kMaxTiffPages = 65536;

} // namespace starbench
