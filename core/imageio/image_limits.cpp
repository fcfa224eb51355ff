#include "core/imageio/image_limits.h"

#include "core/imageio/image_file_error.h"

#include <cerrno>
#include <sys/stat.h>

namespace starbench {
namespace {

std::string sizeText(const DeclaredImage &d)
{
    const std::string frame = std::to_string(d.width) + " x " + std::to_string(d.height) + " pixels";
    return d.frames == 1 ? frame : std::to_string(d.frames) + " frames of " + frame;
}

} // namespace

std::int64_t imageFileSize(const std::filesystem::path &path)
{
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) {
        const bool missing = errno == ENOENT || errno == ENOTDIR;
        throw ImageFileError(path, missing ? ImageFileProblem::kMissing : ImageFileProblem::kUnreadable,
                             missing ? "no such file" : "cannot open the file");
    }
    if (!S_ISREG(status.st_mode))
        throw ImageFileError(path, ImageFileProblem::kUnreadable, "not a regular file");
    return std::int64_t(status.st_size);
}

void checkDeclaredImageSize(const std::filesystem::path &path, const DeclaredImage &d, std::int64_t file_bytes)
{
    const std::string declared = d.format + " header declares " + sizeText(d) + " in a file of "
                                 + std::to_string(file_bytes) + " bytes";
    if (d.width <= 0 || d.height <= 0 || d.frames <= 0)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions, declared + ": an empty image");
    // Each factor is checked before the product, so nothing overflows.
    if (d.width > kMaxFramePixels || d.height > kMaxFramePixels || d.width * d.height > kMaxFramePixels)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             declared + ": more than the " + std::to_string(kMaxFramePixels)
                                 + " pixels (8192 x 8192) a frame may have");
    if (d.frames > kMaxFilePixels || d.width * d.height * d.frames > kMaxFilePixels)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             declared + ": more than the " + std::to_string(kMaxFilePixels)
                                 + " pixels all frames of a file may have together");
    // At most 2^28 pixels of at most 2^31 bits each: no overflow.
    const std::int64_t data_bytes = (d.width * d.height * d.frames * d.bits_per_pixel + 7) / 8;
    if (!d.compressed && file_bytes < d.data_offset + data_bytes)
        throw ImageFileError(path, ImageFileProblem::kTruncated,
                             declared + ": at " + std::to_string(d.bits_per_pixel) + " bits a pixel, "
                                 + std::to_string(data_bytes) + " bytes of data"
                                 + (d.data_offset > 0 ? " after a header of " + std::to_string(d.data_offset) + " bytes" : "")
                                 + " need a file of at least " + std::to_string(d.data_offset + data_bytes) + " bytes");
    if (d.compressed && d.max_expansion > 0 && data_bytes > d.max_expansion * file_bytes)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             declared + ": at " + std::to_string(d.bits_per_pixel) + " bits a pixel, "
                                 + std::to_string(data_bytes) + " bytes of data, more than its compressed data "
                                 + "can hold (at most " + std::to_string(d.max_expansion) + " times the file's size)");
}

} // namespace starbench
