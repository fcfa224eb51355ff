#pragma once

#include "core/spots/image_view.h"
#include "core/spots/spot_measurement.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace starbench {

struct CogOptions {
    double threshold_sigma = 3.0;           // pixels above background + k * noise count
    std::uint16_t saturation_adu = 65535;   // this value or above flags the spot
    double min_snr = 5.0;                   // below this, what crossed the threshold is noise
    double gain_e_per_adu = 1.0;            // for the shot noise in SNR and uncertainty
};

// The thresholded spot of a window, with its pixels, for estimators that re-weight them.
struct ThresholdedSpot {
    SpotMeasurement cog;              // the thresholded centre of gravity and its figures
    std::vector<int> pixel_indices;   // row * width + col of the spot's pixels in the window
    double threshold_adu = 0.0;       // absolute level the pixels exceed
};

// Finds the 8-connected pixels above background + k * noise around the brightest pixel
// of a window and measures their centre of gravity. Background and noise come from the
// window's one-pixel border (median and MAD, so a spot touching the border does not pull
// them). Returns nothing when no pixel rises above the threshold, or when what does has
// an SNR below options.min_snr (noise peaks of an empty window).
// Throws std::invalid_argument for a window smaller than 3 x 3 or impossible options.
std::optional<ThresholdedSpot> findThresholdedSpot(const ImageView16 &window, const CogOptions &options);

// What findThresholdedSpot measures, plus the spot's second moment, with the pixel
// indices written to a caller's buffer (room for width * height ints) instead of a
// vector: the allocation-free form for estimators on a hot path. The number of indices
// written is cog.pixel_count. Same exceptions as findThresholdedSpot.
struct ThresholdedSpotSummary {
    SpotMeasurement cog;
    double threshold_adu = 0.0;
    double radial_moment_px2 = 0.0;  // sum s ((x - cx)^2 + (y - cy)^2) / sum s over the spot
};
std::optional<ThresholdedSpotSummary> measureThresholdedSpot(const ImageView16 &window, const CogOptions &options,
                                                             int *pixel_indices);

// Thresholded centre of gravity of the spot in a window (findThresholdedSpot's `cog`).
// Its uncertainty propagates each pixel's noise (border noise plus shot noise) through
// the weighted mean. Throws std::invalid_argument for a window smaller than 3 x 3.
std::optional<SpotMeasurement> centroidThresholdedCog(const ImageView16 &window,
                                                      const CogOptions &options = {});

struct PixelLocation {
    int x = 0;  // detector column
    int y = 0;  // detector row
    std::uint16_t value = 0;
};

// The brightest pixel of the view, in detector coordinates (first one on ties).
// Throws std::invalid_argument for an empty view.
PixelLocation findBrightestPixel(const ImageView16 &image);

// Median and MAD-based noise sigma of a window's one-pixel border, the level and noise
// every window estimator subtracts and weights with. Noise is at least 0.5 ADU so a
// noiseless window still has finite weights. Requires a window of at least 3 x 3.
struct BorderLevel {
    double background_adu = 0.0;
    double noise_adu = 0.0;
};
BorderLevel windowBorderLevel(const ImageView16 &window);

// Throws std::invalid_argument naming `what` unless the view is at least min_px x min_px
// with a stride that covers its width.
void requireWindow(const ImageView16 &window, int min_px, const char *what);

// Scratch space of `count` elements: on the stack up to StackCount, on the heap beyond, so
// the window estimators allocate nothing for the usual window sizes. Not initialised.
template <typename T, std::size_t StackCount>
class ScratchBuffer {
public:
    explicit ScratchBuffer(std::size_t count)
    {
        if (count > StackCount) {
            heap_.resize(count);
            data_ = heap_.data();
        }
    }
    ScratchBuffer(const ScratchBuffer &) = delete;
    ScratchBuffer &operator=(const ScratchBuffer &) = delete;
    T *data() { return data_; }
    T &operator[](std::size_t i) { return data_[i]; }

private:
    std::array<T, StackCount> stack_;
    std::vector<T> heap_;
    T *data_ = stack_.data();
};

} // namespace starbench
