#include "hal/camera/frame_conversion.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace starbench::hal {
namespace {

// Rec. 601 luma in thousandths.
constexpr std::uint32_t kRed = 299;
constexpr std::uint32_t kGreen = 587;
constexpr std::uint32_t kBlue = 114;

template <typename Sample> Sample sampleAt(const std::uint8_t *row, int index)
{
    Sample s;
    std::memcpy(&s, row + static_cast<std::size_t>(index) * sizeof(Sample), sizeof(Sample));
    return s;
}

// One output pixel from the channels of one input pixel, at 16 bits.
template <typename Sample> std::uint16_t pixelAt(const std::uint8_t *row, int col, int channels)
{
    constexpr std::uint32_t scale = sizeof(Sample) == 1 ? 257u : 1u;
    if (channels == 1)
        return static_cast<std::uint16_t>(sampleAt<Sample>(row, col) * scale);
    const int first = col * channels;
    const std::uint32_t blue = sampleAt<Sample>(row, first);
    const std::uint32_t green = sampleAt<Sample>(row, first + 1);
    const std::uint32_t red = sampleAt<Sample>(row, first + 2);
    const std::uint64_t weighted = std::uint64_t(kRed * red + kGreen * green + kBlue * blue) * scale;
    return static_cast<std::uint16_t>((weighted + 500u) / 1000u);
}

template <typename Sample> void convertRows(const RawCameraFrame &raw, MonoFrame16 &out)
{
    for (int y = 0; y < raw.height; ++y) {
        const std::uint8_t *row = raw.data + static_cast<std::size_t>(y) * raw.row_bytes;
        std::uint16_t *dst = out.pixels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(raw.width);
        for (int x = 0; x < raw.width; ++x)
            dst[x] = pixelAt<Sample>(row, x, raw.channels);
    }
}

} // namespace

MonoFrame16 toMono16(const RawCameraFrame &raw)
{
    if (raw.data == nullptr || raw.width <= 0 || raw.height <= 0)
        throw std::invalid_argument("the camera delivered an empty frame");
    if (raw.channels != 1 && raw.channels != 3 && raw.channels != 4)
        throw std::invalid_argument("the camera delivered " + std::to_string(raw.channels)
                                    + " channels per pixel (1, 3 or 4 can be converted)");
    if (raw.bytes_per_sample != 1 && raw.bytes_per_sample != 2)
        throw std::invalid_argument("the camera delivered " + std::to_string(8 * raw.bytes_per_sample)
                                    + "-bit samples (8 or 16 can be converted)");
    const std::size_t min_row_bytes = static_cast<std::size_t>(raw.width) * static_cast<std::size_t>(raw.channels)
                                      * static_cast<std::size_t>(raw.bytes_per_sample);
    if (raw.row_bytes < min_row_bytes)
        throw std::invalid_argument("the camera's rows are " + std::to_string(raw.row_bytes) + " bytes, shorter than "
                                    + std::to_string(min_row_bytes) + " for " + std::to_string(raw.width) + " pixels");
    MonoFrame16 out;
    out.width = raw.width;
    out.height = raw.height;
    out.source_bits = 8 * raw.bytes_per_sample;
    out.pixels.resize(static_cast<std::size_t>(raw.width) * static_cast<std::size_t>(raw.height));
    if (raw.bytes_per_sample == 1)
        convertRows<std::uint8_t>(raw, out);
    else
        convertRows<std::uint16_t>(raw, out);
    return out;
}

std::optional<PixelWindow> clipWindow(const PixelWindow &window, int width_px, int height_px)
{
    const long long x0 = std::max<long long>(window.x, 0);
    const long long y0 = std::max<long long>(window.y, 0);
    // 64-bit ends, so a huge width cannot overflow.
    const long long x1 = std::min<long long>(static_cast<long long>(window.x) + window.width, width_px);
    const long long y1 = std::min<long long>(static_cast<long long>(window.y) + window.height, height_px);
    if (x1 <= x0 || y1 <= y0)
        return std::nullopt;
    return PixelWindow{static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)};
}

std::vector<std::uint16_t> cropPixels(const MonoFrame16 &frame, const PixelWindow &region)
{
    std::vector<std::uint16_t> pixels;
    pixels.reserve(static_cast<std::size_t>(region.width) * static_cast<std::size_t>(region.height));
    for (int row = region.y; row < region.y + region.height; ++row) {
        const auto begin = frame.pixels.begin() + static_cast<std::ptrdiff_t>(row) * frame.width + region.x;
        pixels.insert(pixels.end(), begin, begin + region.width);
    }
    return pixels;
}

} // namespace starbench::hal
