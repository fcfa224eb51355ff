#include "core/imageio/sample_conversion.h"

#include "core/imageio/image_file_error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace starbench {

void convertSamplesTo16Bit(std::span<const double> samples, const std::filesystem::path &path, Image16 &image)
{
    double min_value = INFINITY;
    double max_value = -INFINITY;
    bool all_integral = true;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double v = samples[i];
        if (!std::isfinite(v)) {
            const std::size_t w = std::size_t(image.width);
            throw ImageFileError(path, ImageFileProblem::kInvalidValues,
                                 "sample at column " + std::to_string(i % w) + ", row " + std::to_string(i / w)
                                     + " is not a finite number");
        }
        min_value = std::min(min_value, v);
        max_value = std::max(max_value, v);
        all_integral = all_integral && v == std::floor(v);
    }
    image.pixels.resize(samples.size());
    if (all_integral && min_value >= 0.0 && max_value <= 65535.0) {
        for (std::size_t i = 0; i < samples.size(); ++i)
            image.pixels[i] = static_cast<std::uint16_t>(samples[i]);
        image.value_offset = 0.0;
        image.value_scale = 1.0;
        return;
    }
    const double range = max_value - min_value;
    image.value_offset = min_value;
    image.value_scale = range > 0.0 ? range / 65535.0 : 1.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double scaled = range > 0.0 ? std::round((samples[i] - min_value) / range * 65535.0) : 0.0;
        image.pixels[i] = static_cast<std::uint16_t>(scaled);
    }
}

} // namespace starbench
