#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace starbench {

// Why an image file could not be read.
enum class ImageFileProblem {
    kMissing,            // no such file
    kUnreadable,         // exists, but cannot be opened or decoded
    kUnsupportedFormat,  // not FITS, PNG, TIFF or binary PGM, or a variant of them we do not read
    kWrongDimensions,    // not a 2-D image (or 3-D cube), empty, or too large
    kTruncated,          // the file ends before its pixel data does
    kInvalidValues,      // samples that cannot become 16-bit pixels (NaN, above maxval)
};

// An image file that could not be read: what() is "<path>: <what was wrong>".
class ImageFileError : public std::runtime_error {
public:
    ImageFileError(const std::filesystem::path &path, ImageFileProblem problem, const std::string &detail)
        : std::runtime_error(path.string() + ": " + detail), path_(path), problem_(problem) {}

    const std::filesystem::path &path() const { return path_; }
    ImageFileProblem problem() const { return problem_; }

private:
    std::filesystem::path path_;
    ImageFileProblem problem_;
};

} // namespace starbench
