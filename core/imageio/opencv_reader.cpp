#include "core/imageio/opencv_reader.h"

#include "core/imageio/encoded_headers.h"
#include "core/imageio/image_file_error.h"
#include "core/imageio/image_limits.h"
#include "core/imageio/image_reader.h"
#include "core/imageio/sample_conversion.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <string>

namespace starbench {
namespace {

int bitsOfDepth(int depth)
{
    switch (depth) {
    case CV_8U: case CV_8S: return 8;
    case CV_16U: case CV_16S: case CV_16F: return 16;
    case CV_32S: case CV_32F: return 32;
    default: return 64;
    }
}

Image16 toImage16(const cv::Mat &page, const std::filesystem::path &path, int page_index)
{
    if (page.dims != 2 || page.rows <= 0 || page.cols <= 0)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             "page " + std::to_string(page_index) + " is not a non-empty 2-D image");
    if (page.channels() != 1)
        throw ImageFileError(path, ImageFileProblem::kUnsupportedFormat,
                             "page " + std::to_string(page_index) + " has " + std::to_string(page.channels())
                                 + " channels; only single-channel (greyscale) images are read");
    Image16 image;
    image.width = page.cols;
    image.height = page.rows;
    image.source_bits = bitsOfDepth(page.depth());
    image.source_is_float = page.depth() == CV_32F || page.depth() == CV_64F || page.depth() == CV_16F;
    image.source_path = path.string();
    image.frame_index = page_index;
    if (page.depth() == CV_8U || page.depth() == CV_16U) {
        cv::Mat as16;
        page.convertTo(as16, CV_16U);  // exact for both depths
        image.pixels.resize(std::size_t(page.rows) * std::size_t(page.cols));
        for (int row = 0; row < page.rows; ++row) {
            const auto *src = as16.ptr<std::uint16_t>(row);
            std::copy(src, src + page.cols, image.pixels.begin() + std::ptrdiff_t(row) * page.cols);
        }
        return image;
    }
    cv::Mat as_double;
    page.convertTo(as_double, CV_64F);
    std::vector<double> samples(std::size_t(page.rows) * std::size_t(page.cols));
    for (int row = 0; row < page.rows; ++row) {
        const auto *src = as_double.ptr<double>(row);
        std::copy(src, src + page.cols, samples.begin() + std::ptrdiff_t(row) * page.cols);
    }
    convertSamplesTo16Bit(samples, path, image);
    return image;
}

} // namespace

std::vector<Image16> readWithOpenCv(const std::filesystem::path &path)
{
    // Every declared size is checked before OpenCV allocates a pixel, and the pages of a
    // TIFF are decoded one at a time, so at most one page's decoded data is held.
    const std::int64_t file_bytes = imageFileSize(path);
    const bool is_png = detectImageFileFormat(path) == ImageFileFormat::kPng;
    const std::vector<DeclaredImage> pages = is_png ? std::vector<DeclaredImage>{readPngHeader(path)}
                                                    : readTiffPages(path);
    std::int64_t total_pixels = 0;
    for (std::size_t i = 0; i < pages.size(); ++i) {
        checkDeclaredImageSize(path, pages[i], file_bytes);
        total_pixels += pages[i].width * pages[i].height;  // each at most kMaxFramePixels: no overflow
        if (total_pixels > kMaxFilePixels)
            throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                                 "TIFF pages 0 .. " + std::to_string(i) + " declare " + std::to_string(total_pixels)
                                     + " pixels together in a file of " + std::to_string(file_bytes)
                                     + " bytes: more than the " + std::to_string(kMaxFilePixels)
                                     + " pixels all frames of a file may have");
    }
    std::vector<Image16> images;
    images.reserve(pages.size());
    for (std::size_t i = 0; i < pages.size(); ++i) {
        std::vector<cv::Mat> decoded;
        bool ok = false;
        try {
            if (is_png) {
                decoded.push_back(cv::imread(path.string(), cv::IMREAD_UNCHANGED));
                ok = !decoded.front().empty();
            } else {
                ok = cv::imreadmulti(path.string(), decoded, int(i), 1, cv::IMREAD_UNCHANGED);
            }
        } catch (const cv::Exception &e) {
            throw ImageFileError(path, ImageFileProblem::kUnreadable, std::string("OpenCV cannot decode it: ") + e.what());
        }
        if (!ok || decoded.size() != 1)
            throw ImageFileError(path, ImageFileProblem::kUnreadable,
                                 "OpenCV cannot decode " + (is_png ? std::string("it") : "page " + std::to_string(i))
                                     + " (corrupt, truncated or an unsupported variant)");
        const cv::Mat &page = decoded.front();
        if (page.cols != pages[i].width || page.rows != pages[i].height)
            throw ImageFileError(path, ImageFileProblem::kUnreadable,
                                 pages[i].format + " decoded as " + std::to_string(page.cols) + " x "
                                     + std::to_string(page.rows) + ", its header declares "
                                     + std::to_string(pages[i].width) + " x " + std::to_string(pages[i].height));
        images.push_back(toImage16(page, path, int(i)));
    }
    return images;
}

} // namespace starbench
