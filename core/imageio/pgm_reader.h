#pragma once

#include "core/imageio/image16.h"

#include <filesystem>

namespace starbench {

// Reads a binary greyscale PGM (P5): header "P5 <width> <height> <maxval>" with
// '#' comments, one whitespace byte, then width * height samples of one byte
// (maxval < 256) or two big-endian bytes (maxval 256 .. 65535). Samples are copied
// exactly; source_bits is the bit width of maxval. Throws ImageFileError for another
// magic (P2 ASCII, P6 colour: kUnsupportedFormat), a bad header (kWrongDimensions or
// kUnreadable), too few data bytes (kTruncated) or a sample above maxval (kInvalidValues).
Image16 readPgm(const std::filesystem::path &path);

} // namespace starbench
