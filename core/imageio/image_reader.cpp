#include "core/imageio/image_reader.h"

#include "core/imageio/fits_reader.h"
#include "core/imageio/image_file_error.h"
#include "core/imageio/opencv_reader.h"
#include "core/imageio/pgm_reader.h"

#include <array>
#include <cstring>
#include <fstream>

namespace starbench {

ImageFileFormat detectImageFileFormat(const std::filesystem::path &path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw ImageFileError(path, ImageFileProblem::kMissing, "no such file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw ImageFileError(path, ImageFileProblem::kUnreadable, "not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw ImageFileError(path, ImageFileProblem::kUnreadable, "cannot open the file");
    std::array<char, 9> head{};
    in.read(head.data(), std::streamsize(head.size()));
    const auto n = std::size_t(in.gcount());
    const auto starts = [&](const char *magic, std::size_t length) {
        return n >= length && std::memcmp(head.data(), magic, length) == 0;
    };
    if (starts("SIMPLE  =", 9))
        return ImageFileFormat::kFits;
    if (starts("\x89PNG\r\n\x1a\n", 8))
        return ImageFileFormat::kPng;
    if (starts("II*\0", 4) || starts("MM\0*", 4))
        return ImageFileFormat::kTiff;
    if (n >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '7')
        return ImageFileFormat::kPgm;
    throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat,
                         n == 0 ? "the file is empty" : "not a FITS, PNG, TIFF or PGM file");
}

std::vector<Image16> readImageFrames(const std::filesystem::path &path)
{
    switch (detectImageFileFormat(path)) {
    case ImageFileFormat::kFits: return readFitsFrames(path);
    case ImageFileFormat::kPgm: return {readPgm(path)};
    case ImageFileFormat::kPng:
    case ImageFileFormat::kTiff: return readWithOpenCv(path);
    }
    throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat, "unknown format");
}

Image16 readImage(const std::filesystem::path &path)
{
    if (detectImageFileFormat(path) == ImageFileFormat::kFits)
        return readFitsFrame(path, 0);
    return readImageFrames(path).front();
}

} // namespace starbench
