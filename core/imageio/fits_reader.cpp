#include "core/imageio/fits_reader.h"

#include "core/imageio/image_file_error.h"
#include "core/imageio/image_limits.h"
#include "core/imageio/sample_conversion.h"

#include <fitsio.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace starbench {
namespace {

std::string cfitsioMessage(int status)
{
    char text[FLEN_STATUS] = {};
    fits_get_errstatus(status, text);
    return std::string(text) + " (cfitsio status " + std::to_string(status) + ")";
}

struct FitsCloser {
    void operator()(fitsfile *file) const
    {
        int status = 0;
        fits_close_file(file, &status);
    }
};
using FitsHandle = std::unique_ptr<fitsfile, FitsCloser>;

// The open file, positioned on its image HDU, and that image's layout.
struct FitsImage {
    FitsHandle file;
    int width = 0;
    int height = 0;
    int frames = 0;
    int source_bits = 0;
    bool is_float = false;
};

[[noreturn]] void fail(const std::filesystem::path &path, int status, const std::string &doing)
{
    const ImageFileProblem problem = status == END_OF_FILE || status == READ_ERROR ? ImageFileProblem::kTruncated
                                                                                 : ImageFileProblem::kUnreadable;
    throw ImageFileError(path, problem, doing + ": " + cfitsioMessage(status));
}

FitsImage openImage(const std::filesystem::path &path)
{
    const std::int64_t file_bytes = imageFileSize(path);
    fitsfile *raw = nullptr;
    int status = 0;
    // The disk-file variant: no cfitsio extended-filename parsing of brackets in the path.
    if (fits_open_diskfile(&raw, path.c_str(), READONLY, &status))
        fail(path, status, "cannot open as FITS");
    FitsImage image;
    image.file.reset(raw);

    int hdu_count = 0;
    fits_get_num_hdus(raw, &hdu_count, &status);
    int naxis = 0;
    int bitpix = 0;
    LONGLONG naxes[3] = {0, 0, 0};
    for (int hdu = 1; hdu <= hdu_count; ++hdu) {
        int hdu_type = 0;
        if (fits_movabs_hdu(raw, hdu, &hdu_type, &status))
            fail(path, status, "cannot read HDU " + std::to_string(hdu));
        if (hdu_type != IMAGE_HDU)
            continue;
        if (fits_get_img_paramll(raw, 3, &bitpix, &naxis, naxes, &status))
            fail(path, status, "cannot read the image header");
        if (naxis > 0)
            break;
    }
    if (naxis != 2 && naxis != 3)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             "FITS image has NAXIS = " + std::to_string(naxis) + "; need 2 (image) or 3 (cube)");
    // The header's size against the file's, before a pixel is allocated: a few kilobytes
    // declaring 45000 x 45000 are refused here.
    LONGLONG header_start = 0, data_start = 0, data_end = 0;
    if (fits_get_hduaddrll(raw, &header_start, &data_start, &data_end, &status))
        fail(path, status, "cannot locate the image data");
    DeclaredImage declared;
    declared.format = "FITS";
    declared.width = naxes[0];
    declared.height = naxes[1];
    declared.frames = naxis == 3 ? naxes[2] : 1;
    declared.bits_per_pixel = std::abs(bitpix);
    declared.data_offset = data_start;
    checkDeclaredImageSize(path, declared, file_bytes);
    image.width = int(naxes[0]);
    image.height = int(naxes[1]);
    image.frames = int(declared.frames);

    int equivalent_type = 0;
    if (fits_get_img_equivtype(raw, &equivalent_type, &status))
        fail(path, status, "cannot read BITPIX");
    image.is_float = equivalent_type == FLOAT_IMG || equivalent_type == DOUBLE_IMG;
    switch (equivalent_type) {
    case BYTE_IMG: case SBYTE_IMG: image.source_bits = 8; break;
    case SHORT_IMG: case USHORT_IMG: image.source_bits = 16; break;
    case LONG_IMG: case ULONG_IMG: case FLOAT_IMG: image.source_bits = 32; break;
    default: image.source_bits = 64; break;
    }
    return image;
}

Image16 readFrame(FitsImage &fits, const std::filesystem::path &path, int frame_index)
{
    const std::size_t count = std::size_t(fits.width) * std::size_t(fits.height);
    std::vector<double> samples(count);
    LONGLONG first_pixel[3] = {1, 1, frame_index + 1};
    int any_null = 0;
    int status = 0;
    if (fits_read_pixll(fits.file.get(), TDOUBLE, first_pixel, LONGLONG(count), nullptr, samples.data(),
                        &any_null, &status))
        fail(path, status, "cannot read the pixels of frame " + std::to_string(frame_index));
    Image16 image;
    image.width = fits.width;
    image.height = fits.height;
    image.source_bits = fits.source_bits;
    image.source_is_float = fits.is_float;
    image.source_path = path.string();
    image.frame_index = frame_index;
    convertSamplesTo16Bit(samples, path, image);
    return image;
}

} // namespace

std::vector<Image16> readFitsFrames(const std::filesystem::path &path)
{
    FitsImage fits = openImage(path);
    std::vector<Image16> frames;
    frames.reserve(std::size_t(fits.frames));
    for (int i = 0; i < fits.frames; ++i)
        frames.push_back(readFrame(fits, path, i));
    return frames;
}

int fitsFrameCount(const std::filesystem::path &path)
{
    return openImage(path).frames;
}

Image16 readFitsFrame(const std::filesystem::path &path, int frame_index)
{
    FitsImage fits = openImage(path);
    if (frame_index < 0 || frame_index >= fits.frames)
        throw ImageFileError(path, ImageFileProblem::kWrongDimensions,
                             "frame " + std::to_string(frame_index) + " requested, the file has "
                                 + std::to_string(fits.frames));
    return readFrame(fits, path, frame_index);
}

} // namespace starbench
