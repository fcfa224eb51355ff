#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "temp_dir.h"

#include <fstream>
#include <gtest/gtest.h>

namespace starbench {
namespace {

ImageFileError errorFor(const std::filesystem::path &path)
{
    try {
        readImage(path);
    } catch (const ImageFileError &e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return ImageFileError(path, ImageFileProblem::kUnreadable, "");
}

TEST(ImageReader, missingFileIsReportedWithItsPath)
{
    test::TempDir dir;
    const ImageFileError e = errorFor(dir.file("nothere.fits"));
    EXPECT_EQ(e.problem(), ImageFileProblem::kMissing);
    EXPECT_NE(std::string(e.what()).find("nothere.fits"), std::string::npos);
}

TEST(ImageReader, unknownAndEmptyFilesAreUnsupported)
{
    test::TempDir dir;
    std::ofstream(dir.file("notes.txt")) << "hello, this is not an image";
    std::ofstream(dir.file("empty.png")).close();
    EXPECT_EQ(errorFor(dir.file("notes.txt")).problem(), ImageFileProblem::kUnsupportedFormat);
    EXPECT_EQ(errorFor(dir.file("empty.png")).problem(), ImageFileProblem::kUnsupportedFormat);
}

TEST(ImageReader, formatComesFromTheContentNotTheExtension)
{
    test::TempDir dir;
    std::ofstream(dir.file("frame.fits"), std::ios::binary) << "P5\n2 1\n255\n" << char(3) << char(9);
    EXPECT_EQ(detectImageFileFormat(dir.file("frame.fits")), ImageFileFormat::kPgm);
    EXPECT_EQ(readImage(dir.file("frame.fits")).at(1, 0), 9);
}

TEST(ImageReader, viewSeesTheWholeImageInDetectorCoordinates)
{
    test::TempDir dir;
    std::ofstream(dir.file("v.pgm"), std::ios::binary) << "P5\n3 2\n255\n" << char(1) << char(2) << char(3)
                                                       << char(4) << char(5) << char(6);
    const Image16 image = readImage(dir.file("v.pgm"));
    const ImageView16 view = image.view();
    EXPECT_EQ(view.width, 3);
    EXPECT_EQ(view.height, 2);
    EXPECT_EQ(view.stride_px, 3);
    EXPECT_EQ(view.origin_x, 0);
    EXPECT_EQ(view.at(2, 1), 6);
    EXPECT_EQ(view.at(0, 1), 4);
}

TEST(ImageReader, aDirectoryIsUnreadable)
{
    test::TempDir dir;
    std::filesystem::create_directory(dir.file("sub"));
    EXPECT_EQ(errorFor(dir.file("sub")).problem(), ImageFileProblem::kUnreadable);
}

} // namespace
} // namespace starbench
