// Files whose headers declare more pixels than they hold, or than any reader takes: each
// is refused from its header, before a pixel is allocated, naming the declared size and
// the file's (docs/GEOMETRY.md, "Image files").
#include "core/imageio/image_file_error.h"
#include "core/imageio/image_limits.h"
#include "core/imageio/image_reader.h"
#include "temp_dir.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace starbench {
namespace {

using Bytes = std::vector<unsigned char>;

void writeFile(const std::filesystem::path &path, const Bytes &bytes)
{
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
}

// A FITS primary header of these cards, padded to whole 2880-byte blocks, then `data_bytes`.
Bytes fitsFile(const std::vector<std::string> &cards, std::size_t data_bytes)
{
    std::string header;
    for (std::string card : cards) {
        card.resize(80, ' ');
        header += card;
    }
    header += std::string("END").append(77, ' ');
    header.resize((header.size() + 2879) / 2880 * 2880, ' ');
    Bytes bytes(header.begin(), header.end());
    bytes.resize(bytes.size() + data_bytes, 0);
    return bytes;
}

std::string card(const std::string &key, const std::string &value)
{
    std::string c = key;
    c.resize(8, ' ');
    std::string v = value;
    if (v.size() < 20)
        v.insert(0, 20 - v.size(), ' ');
    return c + "= " + v;
}

Bytes fitsImage(long width, long height, int bitpix, std::size_t data_bytes, long frames = 0)
{
    std::vector<std::string> cards{card("SIMPLE", "T"), card("BITPIX", std::to_string(bitpix)),
                                   card("NAXIS", frames ? "3" : "2"), card("NAXIS1", std::to_string(width)),
                                   card("NAXIS2", std::to_string(height))};
    if (frames)
        cards.push_back(card("NAXIS3", std::to_string(frames)));
    return fitsFile(cards, data_bytes);
}

void putBigEndian(Bytes &bytes, std::uint32_t value)
{
    for (int shift = 24; shift >= 0; shift -= 8)
        bytes.push_back(static_cast<unsigned char>(value >> shift));
}

std::uint32_t crc32(const unsigned char *data, std::size_t n)
{
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void appendPngChunk(Bytes &png, const char *type, const Bytes &data)
{
    putBigEndian(png, std::uint32_t(data.size()));
    const std::size_t start = png.size();
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), data.begin(), data.end());
    putBigEndian(png, crc32(png.data() + start, png.size() - start));
}

// A PNG whose (valid, CRC-checked) IHDR declares width x height 16-bit grey, followed by
// the IDAT and IEND of a real 1 x 1 image: everything but the size is well formed.
Bytes pngDeclaring(std::uint32_t width, std::uint32_t height)
{
    std::vector<unsigned char> encoded;
    cv::imencode(".png", cv::Mat(1, 1, CV_16UC1, cv::Scalar(7)), encoded);
    Bytes png(encoded.begin(), encoded.begin() + 8);
    Bytes ihdr;
    putBigEndian(ihdr, width);
    putBigEndian(ihdr, height);
    ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});
    appendPngChunk(png, "IHDR", ihdr);
    png.insert(png.end(), encoded.begin() + 8 + 25, encoded.end());  // the real IDAT and IEND
    return png;
}

// A little-endian classic TIFF of one uncompressed or compressed greyscale page whose
// strip is `strip_bytes` long but holds only what follows in the file.
Bytes tiffDeclaring(std::uint32_t width, std::uint32_t height, std::uint16_t compression)
{
    Bytes tiff{'I', 'I', 42, 0, 8, 0, 0, 0};
    struct Entry {
        std::uint16_t tag, type;
        std::uint32_t count, value;
    };
    const std::uint32_t data_offset = 8 + 2 + 10 * 12 + 4;
    const std::array<Entry, 10> entries{{{256, 4, 1, width},
                                         {257, 4, 1, height},
                                         {258, 3, 1, 16},
                                         {259, 3, 1, compression},
                                         {262, 3, 1, 1},
                                         {273, 4, 1, data_offset},
                                         {277, 3, 1, 1},
                                         {278, 4, 1, height},
                                         {279, 4, 1, width * height * 2},
                                         {284, 3, 1, 1}}};
    auto put = [&](std::uint32_t v, int n) {
        for (int i = 0; i < n; ++i)
            tiff.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    put(entries.size(), 2);
    for (const Entry &e : entries) {
        put(e.tag, 2);
        put(e.type, 2);
        put(e.count, 4);
        put(e.value, 4);
    }
    put(0, 4);  // no next page
    tiff.resize(tiff.size() + 64, 0);
    return tiff;
}

ImageFileError errorFor(const std::filesystem::path &path)
{
    try {
        readImageFrames(path);
    } catch (const ImageFileError &e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return ImageFileError(path, ImageFileProblem::kUnreadable, "");
}

void expectMentions(const ImageFileError &e, const std::vector<std::string> &parts)
{
    const std::string message = e.what();
    for (const std::string &part : parts)
        EXPECT_NE(message.find(part), std::string::npos) << "\"" << part << "\" not in: " << message;
}

TEST(DeclaredImageSize, aFewKilobytesOfFitsDeclaringFortyFiveThousandSquaredAreRefusedAtOnce)
{
    test::TempDir dir;
    writeFile(dir.file("bomb.fits"), fitsImage(45000, 45000, 16, 2880));
    const auto start = std::chrono::steady_clock::now();
    const ImageFileError e = errorFor(dir.file("bomb.fits"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"bomb.fits", "45000 x 45000", "in a file of 5760 bytes", "67108864 pixels"});
}

TEST(DeclaredImageSize, aFitsShorterThanItsDeclaredDataIsTruncatedBeforeReading)
{
    test::TempDir dir;
    writeFile(dir.file("short.fits"), fitsImage(4000, 4000, 16, 2880));
    const ImageFileError e = errorFor(dir.file("short.fits"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kTruncated);
    expectMentions(e, {"4000 x 4000", "in a file of 5760 bytes", "32000000 bytes of data", "need a file of at least 32002880"});
}

TEST(DeclaredImageSize, aFitsCubeOverTheFileLimitIsRefused)
{
    test::TempDir dir;
    writeFile(dir.file("cube.fits"), fitsImage(4096, 4096, 16, 2880, 17));
    const ImageFileError e = errorFor(dir.file("cube.fits"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"17 frames of 4096 x 4096", "268435456 pixels all frames"});
}

TEST(DeclaredImageSize, aFitsFrameOverTheLimitIsRefusedEvenWhenTheFileHoldsIt)
{
    test::TempDir dir;
    // 9000 x 9000 x 8 bits: the data are all there (a sparse file), but over 2^26 pixels.
    writeFile(dir.file("large.fits"), fitsImage(9000, 9000, 8, 0));
    std::filesystem::resize_file(dir.file("large.fits"), 2880 + 9000 * 9000);
    const ImageFileError e = errorFor(dir.file("large.fits"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"9000 x 9000", "8192 x 8192"});
}

TEST(DeclaredImageSize, aPgmOverTheFrameLimitIsRefusedFromItsHeader)
{
    test::TempDir dir;
    const std::string header = "P5\n9000 9000\n255\n";
    writeFile(dir.file("large.pgm"), Bytes(header.begin(), header.end()));
    std::filesystem::resize_file(dir.file("large.pgm"), std::uintmax_t(header.size()) + 9000u * 9000u);
    const ImageFileError e = errorFor(dir.file("large.pgm"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"PGM header declares 9000 x 9000", "8192 x 8192"});
}

TEST(DeclaredImageSize, aPngDeclaringMoreThanDeflateCanHoldIsRefusedBeforeDecoding)
{
    test::TempDir dir;
    writeFile(dir.file("lie.png"), pngDeclaring(4000, 4000));
    const ImageFileError e = errorFor(dir.file("lie.png"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"PNG header declares 4000 x 4000", "32000000 bytes of data", "1032 times"});
}

TEST(DeclaredImageSize, aPngOverTheFrameLimitIsRefused)
{
    test::TempDir dir;
    writeFile(dir.file("bomb.png"), pngDeclaring(30000, 30000));
    const ImageFileError e = errorFor(dir.file("bomb.png"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"30000 x 30000", "8192 x 8192"});
}

TEST(DeclaredImageSize, anUncompressedTiffShorterThanItsPageIsTruncated)
{
    test::TempDir dir;
    writeFile(dir.file("lie.tiff"), tiffDeclaring(6000, 6000, 1));
    const ImageFileError e = errorFor(dir.file("lie.tiff"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kTruncated);
    expectMentions(e, {"TIFF page 0 header declares 6000 x 6000", "72000000 bytes of data"});
}

TEST(DeclaredImageSize, anLzwTiffDeclaringMoreThanItsCodecCanHoldIsRefused)
{
    test::TempDir dir;
    writeFile(dir.file("lzw.tiff"), tiffDeclaring(6000, 6000, 5));
    const ImageFileError e = errorFor(dir.file("lzw.tiff"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"6000 x 6000", "4096 times"});
}

TEST(DeclaredImageSize, aTiffOverTheFrameLimitIsRefused)
{
    test::TempDir dir;
    writeFile(dir.file("bomb.tiff"), tiffDeclaring(30000, 30000, 8));
    const ImageFileError e = errorFor(dir.file("bomb.tiff"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kWrongDimensions);
    expectMentions(e, {"30000 x 30000", "8192 x 8192"});
}

TEST(DeclaredImageSize, aTiffWhosePagesLoopIsUnreadable)
{
    test::TempDir dir;
    Bytes tiff = tiffDeclaring(4, 4, 1);
    const std::size_t next = 8 + 2 + 10 * 12;
    tiff[next] = 8;  // the only page's "next page" is itself
    writeFile(dir.file("loop.tiff"), tiff);
    const ImageFileError e = errorFor(dir.file("loop.tiff"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kUnreadable);
    expectMentions(e, {"loops"});
}

TEST(DeclaredImageSize, realFilesAtTheEdgeOfTheirSizeAreRead)
{
    test::TempDir dir;
    const cv::Mat noise = [] {
        cv::Mat m(300, 400, CV_16UC1);
        cv::randu(m, 0, 65535);
        return m;
    }();
    ASSERT_TRUE(cv::imwrite(dir.file("n.png").string(), noise));
    ASSERT_TRUE(cv::imwrite(dir.file("n.tiff").string(), noise, {cv::IMWRITE_TIFF_COMPRESSION, 1}));
    ASSERT_TRUE(cv::imwrite(dir.file("z.tiff").string(), cv::Mat::zeros(300, 400, CV_16UC1)));  // LZW of zeros
    EXPECT_EQ(readImage(dir.file("n.png")).at(399, 299), noise.at<std::uint16_t>(299, 399));
    EXPECT_EQ(readImage(dir.file("n.tiff")).at(5, 7), noise.at<std::uint16_t>(7, 5));
    EXPECT_EQ(readImage(dir.file("z.tiff")).width, 400);
    writeFile(dir.file("small.fits"), fitsImage(3, 2, 8, 2880));  // data padded to a whole block
    EXPECT_EQ(readImage(dir.file("small.fits")).width, 3);
}

} // namespace
} // namespace starbench
