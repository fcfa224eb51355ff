#include "core/imageio/encoded_headers.h"

#include "core/imageio/image_file_error.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <set>
#include <string>

namespace starbench {
namespace {

// Reads a few bytes at an offset, refusing any range outside the file.
class HeaderBytes {
public:
    explicit HeaderBytes(const std::filesystem::path &path)
        : path_(path), size_(imageFileSize(path)), in_(path, std::ios::binary)
    {
        if (!in_)
            throw ImageFileError(path, ImageFileProblem::kUnreadable, "cannot open the file");
    }

    std::int64_t size() const { return size_; }

    // n bytes at offset as an unsigned number of that byte order (n <= 8).
    std::uint64_t number(std::uint64_t offset, int n, bool big_endian, const char *what)
    {
        std::array<unsigned char, 8> bytes{};
        if (offset > std::uint64_t(size_) || std::uint64_t(n) > std::uint64_t(size_) - offset)
            fail(std::string(what) + " lies outside the file (offset " + std::to_string(offset) + ", file of "
                 + std::to_string(size_) + " bytes)");
        in_.seekg(std::streamoff(offset));
        in_.read(reinterpret_cast<char *>(bytes.data()), n);
        if (in_.gcount() != n)
            fail(std::string("cannot read ") + what);
        std::uint64_t value = 0;
        for (int i = 0; i < n; ++i)
            value |= std::uint64_t(bytes[std::size_t(i)]) << (8 * (big_endian ? n - 1 - i : i));
        return value;
    }

    [[noreturn]] void fail(const std::string &detail) const
    {
        throw ImageFileError(path_, ImageFileProblem::kUnreadable, detail);
    }

private:
    const std::filesystem::path &path_;
    std::int64_t size_;
    std::ifstream in_;
};

int pngChannels(std::uint64_t colour_type)
{
    switch (colour_type) {
    case 0: return 1;  // grey
    case 2: return 3;  // RGB
    case 3: return 1;  // palette index
    case 4: return 2;  // grey + alpha
    case 6: return 4;  // RGBA
    default: return 0;
    }
}

// The most a TIFF codec expands its data; 0 when unbounded or unknown.
std::int64_t tiffExpansionBound(std::uint64_t compression)
{
    switch (compression) {
    case 5: return 4096;                // LZW: a code of >= 9 bits stands for at most ~3800 bytes
    case 8: case 32946: return 1032;    // Deflate
    case 32773: return 64;              // PackBits: 2 bytes for a run of 128
    default: return 0;
    }
}

// The TIFF field types' sizes in bytes (BYTE, ASCII, SHORT, LONG, RATIONAL, ..., LONG8).
int tiffTypeSize(std::uint64_t type)
{
    switch (type) {
    case 1: case 2: case 6: case 7: return 1;
    case 3: case 8: return 2;
    case 4: case 9: case 11: case 13: return 4;
    case 5: case 10: case 12: case 16: case 17: case 18: return 8;
    default: return 0;
    }
}

} // namespace

DeclaredImage readPngHeader(const std::filesystem::path &path)
{
    HeaderBytes file(path);
    // Signature (8 bytes), then the IHDR chunk: length 13, "IHDR", width, height, depth, colour.
    if (file.number(12, 4, true, "the PNG's first chunk") != 0x49484452u)  // "IHDR"
        file.fail("PNG does not start with its IHDR chunk");
    DeclaredImage d;
    d.format = "PNG";
    d.width = std::int64_t(file.number(16, 4, true, "the PNG width"));
    d.height = std::int64_t(file.number(20, 4, true, "the PNG height"));
    const std::uint64_t depth = file.number(24, 1, true, "the PNG bit depth");
    const int channels = pngChannels(file.number(25, 1, true, "the PNG colour type"));
    if (channels == 0 || depth == 0 || depth > 16)
        file.fail("PNG IHDR has an invalid bit depth or colour type");
    d.bits_per_pixel = int(depth) * channels;
    d.compressed = true;
    d.max_expansion = kMaxDeflateExpansion;
    return d;
}

std::vector<DeclaredImage> readTiffPages(const std::filesystem::path &path)
{
    HeaderBytes file(path);
    const std::uint64_t order = file.number(0, 2, true, "the TIFF byte order");
    if (order != 0x4949 && order != 0x4D4D)  // "II", "MM"
        file.fail("not a TIFF byte order mark");
    const bool big = order == 0x4D4D;
    const std::uint64_t version = file.number(2, 2, big, "the TIFF version");
    const bool big_tiff = version == 43;
    if (version != 42 && !big_tiff)
        file.fail("TIFF version " + std::to_string(version) + " is neither 42 (TIFF) nor 43 (BigTIFF)");
    const int offset_size = big_tiff ? 8 : 4;
    const int count_size = big_tiff ? 8 : 2;
    const int entry_size = big_tiff ? 20 : 12;
    std::uint64_t ifd = file.number(big_tiff ? 8 : 4, offset_size, big, "the first IFD offset");

    std::vector<DeclaredImage> pages;
    std::set<std::uint64_t> visited;
    while (ifd != 0) {
        if (!visited.insert(ifd).second)
            file.fail("the TIFF's IFD chain loops back to offset " + std::to_string(ifd));
        if (pages.size() >= std::size_t(kMaxTiffPages))
            file.fail("TIFF has more than " + std::to_string(kMaxTiffPages) + " pages");
        const std::uint64_t entries = file.number(ifd, count_size, big, "an IFD");
        if (entries > 65535)
            file.fail("a TIFF IFD declares " + std::to_string(entries) + " entries");
        DeclaredImage page;
        page.format = "TIFF page " + std::to_string(pages.size());
        std::uint64_t bits_per_sample = 1, samples_per_pixel = 1, compression = 1;
        for (std::uint64_t i = 0; i < entries; ++i) {
            const std::uint64_t entry = ifd + std::uint64_t(count_size) + i * std::uint64_t(entry_size);
            const std::uint64_t tag = file.number(entry, 2, big, "an IFD entry");
            if (tag != 256 && tag != 257 && tag != 258 && tag != 259 && tag != 277)
                continue;
            const std::uint64_t type = file.number(entry + 2, 2, big, "an IFD entry");
            const std::uint64_t count = file.number(entry + 4, offset_size, big, "an IFD entry");
            const int size = tiffTypeSize(type);
            if (size == 0 || size > 8 || count == 0)
                file.fail("TIFF tag " + std::to_string(tag) + " has type " + std::to_string(type) + " and count "
                          + std::to_string(count));
            // The first value: inline when all the values fit in the offset field.
            std::uint64_t at = entry + 4 + std::uint64_t(offset_size);
            if (count > std::uint64_t(offset_size) / std::uint64_t(size))
                at = file.number(at, offset_size, big, "an IFD entry's value offset");
            const std::uint64_t value = file.number(at, size, big, "a TIFF tag's value");
            switch (tag) {
            case 256: page.width = std::int64_t(std::min<std::uint64_t>(value, 1ull << 40)); break;
            case 257: page.height = std::int64_t(std::min<std::uint64_t>(value, 1ull << 40)); break;
            case 258: bits_per_sample = value; break;
            case 259: compression = value; break;
            case 277: samples_per_pixel = value; break;
            default: break;
            }
        }
        if (bits_per_sample == 0 || bits_per_sample > 64 || samples_per_pixel == 0 || samples_per_pixel > 65535)
            file.fail(page.format + " has " + std::to_string(samples_per_pixel) + " samples of "
                      + std::to_string(bits_per_sample) + " bits");
        page.bits_per_pixel = int(bits_per_sample * samples_per_pixel);
        page.compressed = compression != 1;
        page.max_expansion = tiffExpansionBound(compression);
        pages.push_back(page);
        ifd = file.number(ifd + std::uint64_t(count_size) + entries * std::uint64_t(entry_size), offset_size, big,
                          "the next IFD offset");
    }
    if (pages.empty())
        file.fail("TIFF has no pages");
    return pages;
}

} // namespace starbench
