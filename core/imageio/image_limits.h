#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace starbench {

// What every reader checks a file's header against before it allocates anything, so a
// small file that declares a huge image is refused at once (docs/GEOMETRY.md, "Image
// files"). The limits are far above any star sensor's detector.
inline constexpr std::int64_t kMaxFramePixels = std::int64_t(1) << 26;  // 67 108 864: 8192 x 8192
inline constexpr std::int64_t kMaxFilePixels = std::int64_t(1) << 28;   // every frame of a file: 512 MiB of 16-bit pixels
// Deflate (PNG) expands its data at most 1032-fold, so a PNG's pixel data is at most this
// many times the size of the file.
inline constexpr std::int64_t kMaxDeflateExpansion = 1032;

// The size a file's header declares.
struct DeclaredImage {
    std::string format;       // "FITS", "PNG", "TIFF", "PGM": for the message
    std::int64_t width = 0;
    std::int64_t height = 0;
    std::int64_t frames = 1;  // planes of a FITS cube, pages of a TIFF
    int bits_per_pixel = 0;   // every sample of a pixel, as stored uncompressed
    // Stored uncompressed: the data start here and must all be in the file.
    std::int64_t data_offset = 0;
    // Compressed (PNG, compressed TIFF pages): the data expand at most max_expansion times
    // the file's size (0: the codec has no known bound; only the pixel limits apply).
    bool compressed = false;
    std::int64_t max_expansion = 0;
};

// The size of a regular file; throws ImageFileError (kMissing, kUnreadable: a directory,
// FIFO or device) otherwise.
std::int64_t imageFileSize(const std::filesystem::path &path);

// Throws ImageFileError naming the file, the declared and the actual size: kWrongDimensions
// for an empty frame or one over kMaxFramePixels / kMaxFilePixels, kTruncated when the file
// is shorter than data_offset + its declared uncompressed data, kWrongDimensions when
// compressed data would have to expand more than max_expansion times the file.
void checkDeclaredImageSize(const std::filesystem::path &path, const DeclaredImage &declared, std::int64_t file_bytes);

} // namespace starbench
