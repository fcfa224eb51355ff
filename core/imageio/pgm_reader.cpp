#include "core/imageio/pgm_reader.h"

#include "core/imageio/image_file_error.h"
#include "core/imageio/image_limits.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace starbench {
namespace {

// Cursor over the header bytes: whitespace and '#' comments separate tokens.
class HeaderParser {
public:
    HeaderParser(const std::vector<char> &bytes, const std::filesystem::path &path) : bytes_(bytes), path_(path) {}

    long long nextNumber(const char *what)
    {
        skipSeparators();
        const std::size_t start = pos_;
        long long value = 0;
        while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
            value = value * 10 + (bytes_[pos_] - '0');
            if (value > std::numeric_limits<int>::max())
                throw ImageFileError(path_, ImageFileProblem::kWrongDimensions,
                                     std::string("PGM ") + what + " is too large");
            ++pos_;
        }
        if (pos_ == start)
            throw ImageFileError(path_, pos_ >= bytes_.size() ? ImageFileProblem::kTruncated
                                                              : ImageFileProblem::kUnreadable,
                                 std::string("PGM header has no ") + what);
        return value;
    }

    // The single whitespace byte that ends the header; the data start right after it.
    std::size_t dataStart()
    {
        if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
            throw ImageFileError(path_, ImageFileProblem::kTruncated, "PGM header does not end before the data");
        return pos_ + 1;
    }

private:
    void skipSeparators()
    {
        while (pos_ < bytes_.size()) {
            if (bytes_[pos_] == '#') {
                while (pos_ < bytes_.size() && bytes_[pos_] != '\n')
                    ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
                ++pos_;
            } else {
                return;
            }
        }
    }

    const std::vector<char> &bytes_;
    const std::filesystem::path &path_;
    std::size_t pos_ = 2;  // after the magic
};

// A header (magic, sizes, maxval and '#' comments) longer than this is not a PGM's.
constexpr std::int64_t kMaxPgmHeaderBytes = 64 * 1024;

} // namespace

Image16 readPgm(const std::filesystem::path &path)
{
    const std::int64_t file_bytes = imageFileSize(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw ImageFileError(path, ImageFileProblem::kUnreadable, "cannot open the file");
    // The header is read from the first bytes only; the data are read once the header's
    // size has been checked against the file's.
    std::vector<char> bytes(std::size_t(std::min<std::int64_t>(file_bytes, kMaxPgmHeaderBytes)));
    in.read(bytes.data(), std::streamsize(bytes.size()));
    bytes.resize(std::size_t(in.gcount()));
    if (bytes.size() < 2 || bytes[0] != 'P')
        throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat, "not a PGM file (no 'P5' magic)");
    if (bytes[1] != '5')
        throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat,
                             std::string("PNM type P") + bytes[1] + " is not supported; only binary greyscale P5");

    HeaderParser header(bytes, path);
    const long long width = header.nextNumber("width");
    const long long height = header.nextNumber("height");
    const long long maxval = header.nextNumber("maxval");
    const std::size_t data_start = header.dataStart();
    if (width <= 0 || height <= 0)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             "PGM size " + std::to_string(width) + " x " + std::to_string(height) + " is empty");
    if (maxval <= 0 || maxval > 65535)
        throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat,
                             "PGM maxval " + std::to_string(maxval) + " is outside 1 .. 65535");

    // Width and height are below 2^31 each, so these products do not overflow.
    const std::size_t bytes_per_sample = maxval < 256 ? 1 : 2;
    const std::size_t sample_count = std::size_t(width) * std::size_t(height);
    const std::size_t needed = sample_count * bytes_per_sample;
    const std::size_t available = std::size_t(file_bytes) - std::min(std::size_t(file_bytes), data_start);
    if (available < needed)
        throw ImageFileError(path, ImageFileProblem::kTruncated,
                             "PGM data has " + std::to_string(available) + " bytes, " + std::to_string(width)
                                 + " x " + std::to_string(height) + " pixels need " + std::to_string(needed));
    DeclaredImage declared;
    declared.format = "PGM";
    declared.width = width;
    declared.height = height;
    declared.bits_per_pixel = int(8 * bytes_per_sample);
    declared.data_offset = std::int64_t(data_start);
    checkDeclaredImageSize(path, declared, file_bytes);

    std::vector<unsigned char> samples(needed);
    in.clear();
    in.seekg(std::streamoff(data_start));
    in.read(reinterpret_cast<char *>(samples.data()), std::streamsize(needed));
    if (std::size_t(in.gcount()) < needed)
        throw ImageFileError(path, ImageFileProblem::kTruncated,
                             "PGM data ended after " + std::to_string(in.gcount()) + " of " + std::to_string(needed)
                                 + " bytes while being read");

    Image16 image;
    image.width = int(width);
    image.height = int(height);
    image.source_path = path.string();
    image.source_bits = 0;
    for (long long m = maxval; m > 0; m >>= 1)
        ++image.source_bits;
    image.pixels.resize(sample_count);
    const unsigned char *data = samples.data();
    for (std::size_t i = 0; i < sample_count; ++i) {
        const unsigned value = bytes_per_sample == 1 ? data[i] : (unsigned(data[2 * i]) << 8) | data[2 * i + 1];
        if (value > maxval)
            throw ImageFileError(path, ImageFileProblem::kInvalidValues,
                                 "PGM sample " + std::to_string(value) + " at column "
                                     + std::to_string(i % std::size_t(width)) + ", row "
                                     + std::to_string(i / std::size_t(width)) + " exceeds maxval "
                                     + std::to_string(maxval));
        image.pixels[i] = static_cast<std::uint16_t>(value);
    }
    return image;
}

} // namespace starbench
