#include "core/imageio/fits_writer.h"
#include "temp_dir.h"

#include <fitsio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

// The file read back by cfitsio, the reference FITS library, independent of the writer.
struct ReadBack {
    long width = 0;
    long height = 0;
    int bitpix = 0;
    std::vector<unsigned short> pixels;
};

ReadBack readWithCfitsio(const std::filesystem::path &path)
{
    fitsfile *file = nullptr;
    int status = 0;
    ReadBack r;
    fits_open_diskfile(&file, path.c_str(), READONLY, &status);
    int naxis = 0;
    long axes[2] = {0, 0};
    fits_get_img_param(file, 2, &r.bitpix, &naxis, axes, &status);
    r.width = axes[0];
    r.height = axes[1];
    r.pixels.resize(static_cast<std::size_t>(r.width * r.height));
    int any_null = 0;
    fits_read_img(file, TUSHORT, 1, r.width * r.height, nullptr, r.pixels.data(), &any_null, &status);
    fits_close_file(file, &status);
    if (status != 0)
        throw std::runtime_error("cfitsio could not read " + path.string() + ", status " + std::to_string(status));
    return r;
}

template <typename T>
T keyOf(const std::filesystem::path &path, const char *keyword, int datatype)
{
    fitsfile *file = nullptr;
    int status = 0;
    T value{};
    fits_open_diskfile(&file, path.c_str(), READONLY, &status);
    fits_read_key(file, datatype, keyword, &value, nullptr, &status);
    fits_close_file(file, &status);
    if (status != 0)
        throw std::runtime_error(std::string("cfitsio could not read ") + keyword + ", status " + std::to_string(status));
    return value;
}

void writeFits16(const std::filesystem::path &path, int width, int height, const std::vector<std::uint16_t> &pixels,
                 const std::vector<FitsCard> &cards)
{
    const std::string bytes = encodeFits16(width, height, pixels, cards);
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string stringKeyOf(const std::filesystem::path &path, const char *keyword)
{
    fitsfile *file = nullptr;
    int status = 0;
    char value[FLEN_VALUE] = {};
    fits_open_diskfile(&file, path.c_str(), READONLY, &status);
    fits_read_key(file, TSTRING, keyword, value, nullptr, &status);
    fits_close_file(file, &status);
    if (status != 0)
        throw std::runtime_error(std::string("cfitsio could not read ") + keyword + ", status " + std::to_string(status));
    return value;
}

TEST(FitsWriter, cfitsioReadsThePixelsAndTheCardsBack)
{
    test::TempDir dir;
    const auto path = dir.file("frame.fits");
    const int width = 5;
    const int height = 3;
    const std::vector<std::uint16_t> pixels{0, 1, 32767, 32768, 65535, 100, 200, 300, 400, 500, 7, 8, 9, 10, 40000};
    writeFits16(path, width, height, pixels,
                {{"EXPTIME", 0.04, "exposure (s)"},
                 {"GAIN", 2.5, "e-/ADU"},
                 {"TBLROT", -12.345678, "table rotation (deg)"},
                 {"FRAMENO", 42LL, ""},
                 {"DATE-OBS", std::string("2026-12-24T21:30:00.125"), "UTC, mid-exposure"},
                 {"INSTRUME", std::string("VHP-ST 20 'b'"), ""}});
    EXPECT_EQ(std::filesystem::file_size(path), 2 * 2880u);  // one header block, one data block

    const ReadBack r = readWithCfitsio(path);
    EXPECT_EQ(r.bitpix, 16);
    EXPECT_EQ(r.width, width);
    EXPECT_EQ(r.height, height);
    EXPECT_EQ(std::vector<std::uint16_t>(r.pixels.begin(), r.pixels.end()), pixels);
    EXPECT_DOUBLE_EQ(keyOf<double>(path, "EXPTIME", TDOUBLE), 0.04);
    EXPECT_DOUBLE_EQ(keyOf<double>(path, "GAIN", TDOUBLE), 2.5);
    EXPECT_DOUBLE_EQ(keyOf<double>(path, "TBLROT", TDOUBLE), -12.345678);
    EXPECT_EQ(keyOf<long>(path, "FRAMENO", TLONG), 42);
    EXPECT_EQ(keyOf<long>(path, "BZERO", TLONG), 32768);
    EXPECT_EQ(stringKeyOf(path, "DATE-OBS"), "2026-12-24T21:30:00.125");
    EXPECT_EQ(stringKeyOf(path, "INSTRUME"), "VHP-ST 20 'b'");
}

TEST(FitsWriter, headerIsWholeBlocksOfEightyCharacterCards)
{
    const std::string header = fitsHeader16(2048, 2048, {{"EXPTIME", 0.1, "s"}});
    ASSERT_EQ(header.size(), 2880u);
    EXPECT_EQ(header.substr(0, 30), "SIMPLE  =                    T");
    EXPECT_EQ(header.substr(80, 30), "BITPIX  =                   16");
    EXPECT_EQ(header.substr(7 * 80, 30), "EXPTIME =                  0.1");
    EXPECT_EQ(header.substr(8 * 80, 80), std::string("END") + std::string(77, ' '));
}

TEST(FitsWriter, badInputIsRefusedByName)
{
    const std::vector<std::uint16_t> four(4, 1);
    EXPECT_THROW(encodeFits16(3, 2, four, {}), std::invalid_argument);
    EXPECT_THROW(encodeFits16(0, 4, four, {}), std::invalid_argument);
    try {
        encodeFits16(2, 2, four, {{"exposure", 1.0, ""}});
        ADD_FAILURE() << "a lower-case keyword was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("exposure"), std::string::npos) << e.what();
    }
    EXPECT_THROW(encodeFits16(2, 2, four, {{"BITPIX", 8LL, ""}}), std::invalid_argument);
    EXPECT_THROW(encodeFits16(2, 2, four, {{"GAIN", std::nan(""), ""}}), std::invalid_argument);
    EXPECT_THROW(encodeFits16(2, 2, four, {{"OBJECT", std::string(80, 'x'), ""}}), std::invalid_argument);
}

TEST(FitsWriter, dataIsBigEndianOffsetByBzeroAndPaddedWithZeros)
{
    const std::string bytes = encodeFits16(3, 1, {0, 32768, 65535}, {});
    ASSERT_EQ(bytes.size(), 2 * 2880u);
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[2880 + i]); };
    EXPECT_EQ(byte(0), 0x80u);  // 0 - 32768 = -32768 = 0x8000
    EXPECT_EQ(byte(1), 0x00u);
    EXPECT_EQ(byte(2), 0x00u);  // 32768 - 32768 = 0
    EXPECT_EQ(byte(3), 0x00u);
    EXPECT_EQ(byte(4), 0x7fu);  // 65535 - 32768 = 32767 = 0x7fff
    EXPECT_EQ(byte(5), 0xffu);
    for (std::size_t i = 6; i < 2880; ++i)
        ASSERT_EQ(byte(i), 0u) << i;
}

} // namespace
} // namespace starbench
