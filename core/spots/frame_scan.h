#pragma once

#include "core/spots/image_view.h"

#include <cstdint>
#include <vector>

namespace starbench {

// Pixel values after dark subtraction: raw - dark + kDarkPedestalAdu, clamped to uint16,
// so noise below the dark level is not clipped at zero.
inline constexpr int kDarkPedestalAdu = 1024;

// Background level and robust noise of a frame from a sparse grid sample (every
// step_px-th pixel of every step_px-th row, masked pixels skipped). Quantiles are
// interpolated within integer values, so a noise of one ADU or less is still resolved.
struct FrameLevel {
    double background_adu = 0.0;
    double noise_adu = 0.0;
    int samples = 0;
};
FrameLevel sampleFrameLevel(const ImageView16 &frame, const ImageView16 *dark, const std::uint8_t *mask,
                            int step_px);

// One 8-connected component of pixels above the threshold.
struct CandidateComponent {
    int area_px = 0;
    int peak_col = 0;            // frame column of the brightest (corrected) pixel
    int peak_row = 0;
    int peak_value = -1;         // corrected value of that pixel
    std::uint16_t max_raw = 0;   // brightest raw value, for saturation
};

struct CandidateScan {
    std::vector<CandidateComponent> components;
    int candidate_pixels = 0;
};

// Scans the frame once for pixels whose corrected value exceeds threshold_adu (masked
// pixels never count) and labels them into 8-connected components by runs.
CandidateScan scanCandidates(const ImageView16 &frame, const ImageView16 *dark, const std::uint8_t *mask,
                             int threshold_adu);

} // namespace starbench
