// FITS files (core/imageio readFitsFrames, cfitsio): frames or an ImageFileError.
#include "fuzz_support.h"

#include "core/imageio/fits_reader.h"
#include "core/imageio/image_file_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const starbench::fuzz::TempDir dir;
    const std::filesystem::path file = dir.write("frame.fits", data, size);
    try {
        const int frames = starbench::fitsFrameCount(file);
        (void)starbench::readFitsFrames(file);
        (void)starbench::readFitsFrame(file, frames - 1);
    } catch (const starbench::ImageFileError &) {
    }
    return 0;
}
