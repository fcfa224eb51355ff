#include "core/imageio/fits_reader.h"
#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "temp_dir.h"

#include <fitsio.h>

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

namespace starbench {
namespace {

// Writes a FITS primary array with cfitsio: `image_type` is the cfitsio BITPIX code
// (USHORT_IMG writes BITPIX 16 with BZERO 32768), `datatype` the C type of `data`.
template <typename T>
void writeFits(const std::filesystem::path &path, int image_type, int datatype, std::vector<long> axes,
               std::vector<T> data)
{
    fitsfile *file = nullptr;
    int status = 0;
    fits_create_diskfile(&file, path.c_str(), &status);
    fits_create_img(file, image_type, int(axes.size()), axes.data(), &status);
    fits_write_img(file, datatype, 1, LONGLONG(data.size()), data.data(), &status);
    fits_close_file(file, &status);
    if (status != 0)
        throw std::runtime_error("cfitsio could not write the fixture, status " + std::to_string(status));
}

ImageFileProblem problemOf(const std::filesystem::path &path)
{
    try {
        readImageFrames(path);
    } catch (const ImageFileError &e) {
        EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
        return e.problem();
    }
    ADD_FAILURE() << "no error for " << path;
    return ImageFileProblem::kUnreadable;
}

TEST(FitsReader, unsigned16BitWithBzeroIsCopiedExactly)
{
    test::TempDir dir;
    const std::vector<unsigned short> data{0, 1, 32767, 32768, 40000, 65535};
    writeFits(dir.file("u16.fits"), USHORT_IMG, TUSHORT, {3, 2}, data);
    const Image16 image = readImage(dir.file("u16.fits"));
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.pixels, std::vector<std::uint16_t>(data.begin(), data.end()));
    EXPECT_EQ(image.source_bits, 16);
    EXPECT_TRUE(image.isLosslessCopy());
    EXPECT_EQ(image.at(2, 1), 65535);  // row 1 is the second stored row
}

TEST(FitsReader, eightBitIsCopiedExactly)
{
    test::TempDir dir;
    const std::vector<unsigned char> data{0, 7, 128, 255};
    writeFits(dir.file("u8.fits"), BYTE_IMG, TBYTE, {2, 2}, data);
    const Image16 image = readImage(dir.file("u8.fits"));
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, 7, 128, 255}));
    EXPECT_EQ(image.source_bits, 8);
}

TEST(FitsReader, thirtyTwoBitIntegersInRangeAreCopiedAndOthersScaled)
{
    test::TempDir dir;
    writeFits(dir.file("in.fits"), LONG_IMG, TINT, {3, 1}, std::vector<int>{0, 1234, 65535});
    const Image16 in_range = readImage(dir.file("in.fits"));
    EXPECT_EQ(in_range.pixels, (std::vector<std::uint16_t>{0, 1234, 65535}));
    EXPECT_TRUE(in_range.isLosslessCopy());
    EXPECT_EQ(in_range.source_bits, 32);

    writeFits(dir.file("wide.fits"), LONG_IMG, TINT, {3, 1}, std::vector<int>{-100, 0, 100000});
    const Image16 wide = readImage(dir.file("wide.fits"));
    EXPECT_EQ(wide.pixels, (std::vector<std::uint16_t>{0, std::uint16_t(std::lround(100.0 / 100100.0 * 65535.0)),
                                                       65535}));
    EXPECT_DOUBLE_EQ(wide.value_offset, -100.0);
    EXPECT_DOUBLE_EQ(wide.value_scale, 100100.0 / 65535.0);
}

TEST(FitsReader, floatWithFractionsIsScaledOntoTheFullRange)
{
    test::TempDir dir;
    writeFits(dir.file("f.fits"), FLOAT_IMG, TFLOAT, {2, 2}, std::vector<float>{0.5f, 1.0f, 1.5f, 2.5f});
    const Image16 image = readImage(dir.file("f.fits"));
    EXPECT_TRUE(image.source_is_float);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, std::uint16_t(std::lround(0.25 * 65535.0)),
                                                        std::uint16_t(std::lround(0.5 * 65535.0)), 65535}));
    EXPECT_NEAR(image.value_offset + image.value_scale * image.at(1, 1), 2.5, 1e-12);
}

TEST(FitsReader, floatHoldingWholeCountsIsCopiedExactly)
{
    test::TempDir dir;
    writeFits(dir.file("f.fits"), FLOAT_IMG, TFLOAT, {2, 1}, std::vector<float>{100.0f, 4000.0f});
    const Image16 image = readImage(dir.file("f.fits"));
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{100, 4000}));
    EXPECT_TRUE(image.isLosslessCopy());
}

TEST(FitsReader, notANumberIsRejectedNamingThePixel)
{
    test::TempDir dir;
    writeFits(dir.file("nan.fits"), FLOAT_IMG, TFLOAT, {2, 2}, std::vector<float>{1.0f, 2.0f, NAN, 4.0f});
    try {
        readImage(dir.file("nan.fits"));
        FAIL() << "NaN accepted";
    } catch (const ImageFileError &e) {
        EXPECT_EQ(e.problem(), ImageFileProblem::kInvalidValues);
        EXPECT_NE(std::string(e.what()).find("column 0, row 1"), std::string::npos) << e.what();
    }
}

TEST(FitsReader, cubeIsReadAsASequenceOfFrames)
{
    test::TempDir dir;
    std::vector<unsigned short> data(3 * 2 * 4);
    for (std::size_t i = 0; i < data.size(); ++i)
        data[i] = static_cast<unsigned short>(1000 * i + 7);
    writeFits(dir.file("cube.fits"), USHORT_IMG, TUSHORT, {3, 2, 4}, data);

    const std::vector<Image16> frames = readImageFrames(dir.file("cube.fits"));
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(fitsFrameCount(dir.file("cube.fits")), 4);
    for (int f = 0; f < 4; ++f) {
        EXPECT_EQ(frames[f].frame_index, f);
        for (int row = 0; row < 2; ++row)
            for (int col = 0; col < 3; ++col)
                EXPECT_EQ(frames[f].at(col, row), data[std::size_t(f * 6 + row * 3 + col)]);
    }
    EXPECT_EQ(readFitsFrame(dir.file("cube.fits"), 2).pixels, frames[2].pixels);
    EXPECT_THROW(readFitsFrame(dir.file("cube.fits"), 4), ImageFileError);
}

TEST(FitsReader, oneDimensionalDataIsRejectedAsWrongDimensions)
{
    test::TempDir dir;
    writeFits(dir.file("line.fits"), SHORT_IMG, TSHORT, {5}, std::vector<short>{1, 2, 3, 4, 5});
    EXPECT_EQ(problemOf(dir.file("line.fits")), ImageFileProblem::kWrongDimensions);
}

TEST(FitsReader, truncatedDataIsReportedAsTruncated)
{
    test::TempDir dir;
    writeFits(dir.file("big.fits"), USHORT_IMG, TUSHORT, {100, 100}, std::vector<unsigned short>(10000, 5));
    std::filesystem::resize_file(dir.file("big.fits"), 2880 + 5000);  // header block + part of the data
    EXPECT_EQ(problemOf(dir.file("big.fits")), ImageFileProblem::kTruncated);
}

} // namespace
} // namespace starbench
