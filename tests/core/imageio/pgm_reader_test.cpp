#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "core/imageio/pgm_reader.h"
#include "temp_dir.h"

#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace starbench {
namespace {

void writeBytes(const std::filesystem::path &path, const std::string &header, const std::vector<unsigned char> &data)
{
    std::ofstream out(path, std::ios::binary);
    out << header;
    out.write(reinterpret_cast<const char *>(data.data()), std::streamsize(data.size()));
}

ImageFileProblem pgmProblem(const std::filesystem::path &path, std::string *message = nullptr)
{
    try {
        readPgm(path);
    } catch (const ImageFileError &e) {
        if (message)
            *message = e.what();
        EXPECT_EQ(e.path(), path);
        return e.problem();
    }
    ADD_FAILURE() << "no error for " << path;
    return ImageFileProblem::kUnreadable;
}

TEST(PgmReader, sixteenBitIsBigEndianAndCopiedExactly)
{
    test::TempDir dir;
    // 2 x 2, maxval 65535: 0x0102, 0xFFFF, 0x0000, 0x8001
    writeBytes(dir.file("a.pgm"), "P5\n# written by the test\n2 2\n65535\n",
               {0x01, 0x02, 0xFF, 0xFF, 0x00, 0x00, 0x80, 0x01});
    const Image16 image = readImage(dir.file("a.pgm"));
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0x0102, 0xFFFF, 0x0000, 0x8001}));
    EXPECT_EQ(image.source_bits, 16);
    EXPECT_EQ(image.source_path, dir.file("a.pgm").string());
}

TEST(PgmReader, eightBitUsesOneBytePerSample)
{
    test::TempDir dir;
    writeBytes(dir.file("b.pgm"), "P5 3 1 255\n", {0, 128, 255});
    const Image16 image = readPgm(dir.file("b.pgm"));
    EXPECT_EQ(image.width, 3);
    EXPECT_EQ(image.height, 1);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, 128, 255}));
    EXPECT_EQ(image.source_bits, 8);
}

TEST(PgmReader, twelveBitMaxvalIsReportedAsTwelveSourceBits)
{
    test::TempDir dir;
    writeBytes(dir.file("c.pgm"), "P5\n1 2\n4095\n", {0x0F, 0xFF, 0x00, 0x10});
    const Image16 image = readPgm(dir.file("c.pgm"));
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{4095, 16}));
    EXPECT_EQ(image.source_bits, 12);
}

TEST(PgmReader, truncatedDataIsReportedWithTheByteCounts)
{
    test::TempDir dir;
    writeBytes(dir.file("short.pgm"), "P5\n4 4\n65535\n", std::vector<unsigned char>(31, 0x11));
    std::string message;
    EXPECT_EQ(pgmProblem(dir.file("short.pgm"), &message), ImageFileProblem::kTruncated);
    EXPECT_NE(message.find("short.pgm"), std::string::npos) << message;
    EXPECT_NE(message.find("31 bytes"), std::string::npos) << message;
    EXPECT_NE(message.find("need 32"), std::string::npos) << message;
}

TEST(PgmReader, headerWithoutDataIsTruncated)
{
    test::TempDir dir;
    writeBytes(dir.file("h.pgm"), "P5\n4 4", {});
    EXPECT_EQ(pgmProblem(dir.file("h.pgm")), ImageFileProblem::kTruncated);
}

TEST(PgmReader, asciiAndColourVariantsAreUnsupported)
{
    test::TempDir dir;
    writeBytes(dir.file("ascii.pgm"), "P2\n1 1\n255\n7\n", {});
    writeBytes(dir.file("colour.ppm"), "P6\n1 1\n255\n", {1, 2, 3});
    EXPECT_EQ(pgmProblem(dir.file("ascii.pgm")), ImageFileProblem::kUnsupportedFormat);
    EXPECT_EQ(pgmProblem(dir.file("colour.ppm")), ImageFileProblem::kUnsupportedFormat);
}

TEST(PgmReader, maxvalAbove16BitsAndSamplesAboveMaxvalAreRejected)
{
    test::TempDir dir;
    writeBytes(dir.file("wide.pgm"), "P5\n1 1\n70000\n", {0, 0, 0});
    writeBytes(dir.file("over.pgm"), "P5\n2 1\n1000\n", {0x03, 0xE8, 0x03, 0xE9});
    writeBytes(dir.file("empty.pgm"), "P5\n0 3\n255\n", {});
    EXPECT_EQ(pgmProblem(dir.file("wide.pgm")), ImageFileProblem::kUnsupportedFormat);
    EXPECT_EQ(pgmProblem(dir.file("over.pgm")), ImageFileProblem::kInvalidValues);
    EXPECT_EQ(pgmProblem(dir.file("empty.pgm")), ImageFileProblem::kWrongDimensions);
}

} // namespace
} // namespace starbench
