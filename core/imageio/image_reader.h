#pragma once

#include "core/imageio/image16.h"

#include <filesystem>
#include <vector>

namespace starbench {

enum class ImageFileFormat { kFits, kPgm, kPng, kTiff };

// The format of a file from its first bytes (not its extension): "SIMPLE  =" FITS,
// "P5" PGM (other "P" magics too, to be rejected by the PGM reader), PNG's signature,
// "II*\0" / "MM\0*" TIFF. Throws ImageFileError: kMissing, kUnreadable, or
// kUnsupportedFormat for anything else.
ImageFileFormat detectImageFileFormat(const std::filesystem::path &path);

// Every frame of an image file: the planes of a FITS cube, the pages of a TIFF, or
// the one image of a PNG or PGM. docs/GEOMETRY.md ("Image files") states the rules.
std::vector<Image16> readImageFrames(const std::filesystem::path &path);

// The first (or only) frame.
Image16 readImage(const std::filesystem::path &path);

} // namespace starbench
