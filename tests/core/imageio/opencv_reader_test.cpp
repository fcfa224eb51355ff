#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "temp_dir.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>
#include <vector>

namespace starbench {
namespace {

// A w x h ramp with distinct values, so a transposed or flipped read shows.
template <typename T>
cv::Mat ramp(int width, int height, int type, double step)
{
    cv::Mat m(height, width, type);
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col)
            m.at<T>(row, col) = static_cast<T>(step * (row * width + col));
    return m;
}

template <typename T>
void expectSamePixels(const Image16 &image, const cv::Mat &m)
{
    ASSERT_EQ(image.width, m.cols);
    ASSERT_EQ(image.height, m.rows);
    for (int row = 0; row < m.rows; ++row)
        for (int col = 0; col < m.cols; ++col)
            ASSERT_EQ(image.at(col, row), m.at<T>(row, col)) << "at " << col << ", " << row;
}

TEST(OpenCvReader, sixteenBitPngIsCopiedExactly)
{
    test::TempDir dir;
    const cv::Mat m = ramp<std::uint16_t>(7, 5, CV_16UC1, 1871.0);
    ASSERT_TRUE(cv::imwrite(dir.file("a.png").string(), m));
    const Image16 image = readImage(dir.file("a.png"));
    expectSamePixels<std::uint16_t>(image, m);
    EXPECT_EQ(image.source_bits, 16);
    EXPECT_TRUE(image.isLosslessCopy());
}

TEST(OpenCvReader, eightBitPngKeepsItsValues)
{
    test::TempDir dir;
    const cv::Mat m = ramp<std::uint8_t>(6, 4, CV_8UC1, 10.0);
    ASSERT_TRUE(cv::imwrite(dir.file("b.png").string(), m));
    const Image16 image = readImage(dir.file("b.png"));
    expectSamePixels<std::uint8_t>(image, m);
    EXPECT_EQ(image.source_bits, 8);
}

TEST(OpenCvReader, sixteenBitTiffIsCopiedExactly)
{
    test::TempDir dir;
    const cv::Mat m = ramp<std::uint16_t>(9, 3, CV_16UC1, 2400.0);
    ASSERT_TRUE(cv::imwrite(dir.file("c.tif").string(), m));
    expectSamePixels<std::uint16_t>(readImage(dir.file("c.tif")), m);
}

TEST(OpenCvReader, multiPageTiffGivesOneFramePerPage)
{
    test::TempDir dir;
    const std::vector<cv::Mat> pages{ramp<std::uint16_t>(4, 4, CV_16UC1, 3.0),
                                     ramp<std::uint16_t>(4, 4, CV_16UC1, 5.0)};
    ASSERT_TRUE(cv::imwritemulti(dir.file("d.tif").string(), pages));
    const std::vector<Image16> frames = readImageFrames(dir.file("d.tif"));
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[1].frame_index, 1);
    expectSamePixels<std::uint16_t>(frames[0], pages[0]);
    expectSamePixels<std::uint16_t>(frames[1], pages[1]);
}

TEST(OpenCvReader, floatTiffIsScaledByTheSharedRule)
{
    test::TempDir dir;
    cv::Mat m(1, 3, CV_32FC1);
    m.at<float>(0, 0) = -1.0f;
    m.at<float>(0, 1) = 0.0f;
    m.at<float>(0, 2) = 3.0f;
    ASSERT_TRUE(cv::imwrite(dir.file("f.tif").string(), m));
    const Image16 image = readImage(dir.file("f.tif"));
    EXPECT_TRUE(image.source_is_float);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, std::uint16_t(std::lround(65535.0 / 4.0)), 65535}));
    EXPECT_DOUBLE_EQ(image.value_offset, -1.0);
    EXPECT_DOUBLE_EQ(image.value_scale, 4.0 / 65535.0);
}

TEST(OpenCvReader, colourImagesAreRejected)
{
    test::TempDir dir;
    ASSERT_TRUE(cv::imwrite(dir.file("rgb.png").string(), cv::Mat(3, 3, CV_8UC3, cv::Scalar(1, 2, 3))));
    try {
        readImage(dir.file("rgb.png"));
        FAIL() << "colour accepted";
    } catch (const ImageFileError &e) {
        EXPECT_EQ(e.problem(), ImageFileProblem::kUnsupportedFormat);
        EXPECT_NE(std::string(e.what()).find("3 channels"), std::string::npos) << e.what();
    }
}

TEST(OpenCvReader, corruptPngIsUnreadable)
{
    test::TempDir dir;
    ASSERT_TRUE(cv::imwrite(dir.file("t.png").string(), ramp<std::uint16_t>(64, 64, CV_16UC1, 7.0)));
    std::filesystem::resize_file(dir.file("t.png"), 40);  // signature and part of IHDR only
    try {
        readImage(dir.file("t.png"));
        FAIL() << "truncated PNG accepted";
    } catch (const ImageFileError &e) {
        EXPECT_EQ(e.problem(), ImageFileProblem::kUnreadable);
        EXPECT_NE(std::string(e.what()).find("t.png"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench
