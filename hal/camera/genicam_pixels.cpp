#include "hal/camera/genicam_pixels.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace starbench::hal {

std::size_t genicamImageBytes(std::string_view format, int width, int height)
{
    const std::size_t pixels = static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0));
    if (format == "Mono8")
        return pixels;
    if (format == "Mono12" || format == "Mono16")
        return 2 * pixels;
    if (format == "Mono12p" || format == "Mono12Packed")
        return (3 * pixels + 1) / 2;
    throw std::invalid_argument("pixel format " + std::string(format) + " is not read (known: Mono8, Mono12, Mono12p, "
                                "Mono12Packed, Mono16)");
}

std::vector<std::uint16_t> unpackGenicamPixels(std::string_view format, const std::uint8_t *data, std::size_t size,
                                               int width, int height)
{
    if (width < 1 || height < 1)
        throw std::invalid_argument("a " + std::string(format) + " image of " + std::to_string(width) + " x "
                                    + std::to_string(height) + " px has no pixel");
    const std::size_t needed = genicamImageBytes(format, width, height);
    if (data == nullptr || size < needed)
        throw std::invalid_argument("a " + std::string(format) + " image of " + std::to_string(width) + " x "
                                    + std::to_string(height) + " px needs " + std::to_string(needed) + " bytes, the buffer has "
                                    + std::to_string(data ? size : 0));
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint16_t> pixels(n);
    if (format == "Mono8") {
        std::copy(data, data + n, pixels.begin());
    } else if (format == "Mono12" || format == "Mono16") {
        const std::uint16_t mask = format == "Mono12" ? 0x0FFF : 0xFFFF;
        for (std::size_t i = 0; i < n; ++i)
            pixels[i] = static_cast<std::uint16_t>((data[2 * i] | (data[2 * i + 1] << 8)) & mask);
    } else {
        const bool pfnc = format == "Mono12p";
        for (std::size_t i = 0; i < n; i += 2) {
            const std::uint8_t *b = data + 3 * (i / 2);
            if (pfnc) {
                pixels[i] = static_cast<std::uint16_t>(b[0] | ((b[1] & 0x0F) << 8));
                if (i + 1 < n)
                    pixels[i + 1] = static_cast<std::uint16_t>((b[1] >> 4) | (b[2] << 4));
            } else {
                pixels[i] = static_cast<std::uint16_t>((b[0] << 4) | (b[1] & 0x0F));
                if (i + 1 < n)
                    pixels[i + 1] = static_cast<std::uint16_t>((b[2] << 4) | (b[1] >> 4));
            }
        }
    }
    return pixels;
}

double DeviceClockMap::exposureStartS(std::uint64_t device_ns, double arrival_bench_s, double exposure_s)
{
    if (device_ns == 0) {  // no stamp: the arrival is all there is
        last_latency_s_ = 0.0;
        return arrival_bench_s - exposure_s;
    }
    const double device_s = static_cast<double>(device_ns) * 1e-9;
    offsets_.push_back(arrival_bench_s - device_s - exposure_s);
    if (offsets_.size() > window_)
        offsets_.pop_front();
    offset_s_ = *std::min_element(offsets_.begin(), offsets_.end());
    const double start_s = device_s + offset_s_;
    last_latency_s_ = arrival_bench_s - exposure_s - start_s;
    return start_s;
}

} // namespace starbench::hal
