// Binary PGM files (core/imageio readPgm): an image or an ImageFileError.
#include "fuzz_support.h"

#include "core/imageio/image_file_error.h"
#include "core/imageio/pgm_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const starbench::fuzz::TempDir dir;
    const std::filesystem::path file = dir.write("frame.pgm", data, size);
    try {
        (void)starbench::readPgm(file);
    } catch (const starbench::ImageFileError &) {
    }
    return 0;
}
