#include "core/spots/detection.h"

#include "core/spots/frame_scan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

void validate(const ImageView16 &frame, const DetectionOptions &o)
{
    if (frame.empty())
        throw std::invalid_argument("spot detection needs a non-empty frame, got "
                                    + std::to_string(frame.width) + " x " + std::to_string(frame.height));
    if (frame.stride_px < frame.width)
        throw std::invalid_argument("spot detection: frame stride " + std::to_string(frame.stride_px)
                                    + " px is less than its width " + std::to_string(frame.width));
    if (o.window_px < 5 || o.window_px % 2 == 0)
        throw std::invalid_argument("spot detection: window_px must be odd and at least 5, got "
                                    + std::to_string(o.window_px));
    if (frame.width < o.window_px || frame.height < o.window_px)
        throw std::invalid_argument("spot detection: frame " + std::to_string(frame.width) + " x "
                                    + std::to_string(frame.height) + " is smaller than the "
                                    + std::to_string(o.window_px) + " px centroid window");
    if (!(o.threshold_sigma > 0.0) || !std::isfinite(o.threshold_sigma))
        throw std::invalid_argument("spot detection: threshold_sigma must be a positive number, got "
                                    + std::to_string(o.threshold_sigma));
    if (o.min_area_px < 1 || o.max_area_px < o.min_area_px)
        throw std::invalid_argument("spot detection: need 1 <= min_area_px <= max_area_px, got "
                                    + std::to_string(o.min_area_px) + " and " + std::to_string(o.max_area_px));
    if (!(o.hot_pixel_contrast > 1.0) || !std::isfinite(o.hot_pixel_contrast))
        throw std::invalid_argument("spot detection: hot_pixel_contrast must be a number above 1, got "
                                    + std::to_string(o.hot_pixel_contrast));
    if (o.background_sample_step_px < 1)
        throw std::invalid_argument("spot detection: background_sample_step_px must be at least 1, got "
                                    + std::to_string(o.background_sample_step_px));
    if (std::isnan(o.duplicate_distance_px) || o.duplicate_distance_px < 0.0)
        throw std::invalid_argument("spot detection: duplicate_distance_px must be >= 0");
    const auto frame_px = static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
    if (o.bad_pixel_mask && o.bad_pixel_mask_size_px != frame_px)
        throw std::invalid_argument("spot detection: bad-pixel mask has " + std::to_string(o.bad_pixel_mask_size_px)
                                    + " entries, the frame " + std::to_string(frame_px) + " pixels");
    if (o.dark_frame
        && (o.dark_frame->empty() || o.dark_frame->width != frame.width || o.dark_frame->height != frame.height
            || o.dark_frame->stride_px < o.dark_frame->width))
        throw std::invalid_argument("spot detection: dark frame is " + std::to_string(o.dark_frame->width) + " x "
                                    + std::to_string(o.dark_frame->height) + ", the frame "
                                    + std::to_string(frame.width) + " x " + std::to_string(frame.height));
    validateEstimatorOptions(o.estimator_options);
}

// Mean of the 8-neighbours of (c, r) in a size x size window that `usable` accepts.
template <typename Usable>
double neighbourMean(const std::vector<std::uint16_t> &window, int size, int c, int r, Usable usable)
{
    double sum = 0.0;
    int n = 0;
    for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
            const int nc = c + dc;
            const int nr = r + dr;
            if ((dc || dr) && nc >= 0 && nr >= 0 && nc < size && nr < size && usable(nc, nr)) {
                sum += window[static_cast<std::size_t>(nr * size + nc)];
                ++n;
            }
        }
    return n ? sum / n : -1.0;
}

// Copies the window at (x0, y0) with the dark subtracted, then repairs masked bad
// pixels and hot pixels with the mean of their neighbours; returns the flags raised.
std::uint32_t prepareWindow(const ImageView16 &frame, const DetectionOptions &o, const FrameLevel &level,
                            int x0, int y0, std::vector<std::uint16_t> &window)
{
    const int size = o.window_px;
    std::uint32_t flags = 0;
    for (int r = 0; r < size; ++r) {
        const std::uint16_t *raw = frame.pixels + static_cast<std::ptrdiff_t>(y0 + r) * frame.stride_px + x0;
        std::uint16_t *out = window.data() + static_cast<std::ptrdiff_t>(r) * size;
        if (o.dark_frame) {
            const std::uint16_t *dark = o.dark_frame->pixels + static_cast<std::ptrdiff_t>(y0 + r) * o.dark_frame->stride_px + x0;
            for (int c = 0; c < size; ++c)
                out[c] = static_cast<std::uint16_t>(std::clamp(raw[c] - dark[c] + kDarkPedestalAdu, 0, 65535));
        } else {
            std::copy(raw, raw + size, out);
        }
    }
    auto masked = [&](int c, int r) {
        return o.bad_pixel_mask
               && o.bad_pixel_mask[static_cast<std::size_t>(y0 + r) * static_cast<std::size_t>(frame.width)
                                   + static_cast<std::size_t>(x0 + c)];
    };
    if (o.bad_pixel_mask) {
        for (int r = 0; r < size; ++r)
            for (int c = 0; c < size; ++c)
                if (masked(c, r)) {
                    const double mean = neighbourMean(window, size, c, r, [&](int nc, int nr) { return !masked(nc, nr); });
                    window[static_cast<std::size_t>(r * size + c)] =
                        static_cast<std::uint16_t>(std::lround(mean >= 0.0 ? mean : level.background_adu));
                    flags |= kSpotBadPixel;
                }
    }
    // A hot pixel stands far above its brightest 4-neighbour; even a 0.35 px PSF centred
    // on a pixel puts 1/11 of its peak into each neighbour.
    const double background = level.background_adu;
    const double floor = level.noise_adu;
    auto signal = [&](int c, int r) {
        return window[static_cast<std::size_t>(r * size + c)] - background;
    };
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            const double s = signal(c, r);
            if (s <= o.threshold_sigma * floor)
                continue;
            double brightest = floor;
            if (c > 0) brightest = std::max(brightest, signal(c - 1, r));
            if (c + 1 < size) brightest = std::max(brightest, signal(c + 1, r));
            if (r > 0) brightest = std::max(brightest, signal(c, r - 1));
            if (r + 1 < size) brightest = std::max(brightest, signal(c, r + 1));
            if (s > o.hot_pixel_contrast * brightest) {
                const double mean = neighbourMean(window, size, c, r, [](int, int) { return true; });
                window[static_cast<std::size_t>(r * size + c)] = static_cast<std::uint16_t>(std::lround(mean));
                flags |= kSpotHotPixel;
            }
        }
    return flags;
}

} // namespace

DetectionResult detectSpots(const ImageView16 &frame, const DetectionOptions &options)
{
    validate(frame, options);
    DetectionResult result;
    const FrameLevel level = sampleFrameLevel(frame, options.dark_frame, options.bad_pixel_mask,
                                              options.background_sample_step_px);
    if (level.samples == 0)
        throw std::invalid_argument("spot detection: every background sample pixel is masked as bad");
    result.background_adu = level.background_adu;
    result.noise_adu = level.noise_adu;
    result.threshold_adu = level.background_adu + options.threshold_sigma * level.noise_adu;
    const int threshold = static_cast<int>(std::floor(std::min(result.threshold_adu, 1e9)));
    CandidateScan scan = scanCandidates(frame, options.dark_frame, options.bad_pixel_mask, threshold);
    result.candidate_pixels = scan.candidate_pixels;
    result.components = static_cast<int>(scan.components.size());

    // Brightest first, so a duplicate of a star is always the fainter copy.
    std::sort(scan.components.begin(), scan.components.end(),
              [](const CandidateComponent &a, const CandidateComponent &b) { return a.peak_value > b.peak_value; });
    EstimatorOptions estimator_options = options.estimator_options;
    estimator_options.saturation_adu = 65535;  // saturation is judged on the raw pixels, below
    const int half = options.window_px / 2;
    std::vector<std::uint16_t> window(static_cast<std::size_t>(options.window_px * options.window_px));
    for (const CandidateComponent &comp : scan.components) {
        if (comp.area_px < options.min_area_px || comp.area_px > options.max_area_px) {
            ++result.rejected_components;
            continue;
        }
        const int x0 = std::clamp(comp.peak_col - half, 0, frame.width - options.window_px);
        const int y0 = std::clamp(comp.peak_row - half, 0, frame.height - options.window_px);
        std::uint32_t flags = prepareWindow(frame, options, level, x0, y0, window);
        if (x0 != comp.peak_col - half || y0 != comp.peak_row - half)
            flags |= kSpotTouchesEdge;
        const ImageView16 view{window.data(), options.window_px, options.window_px, options.window_px,
                               frame.origin_x + x0, frame.origin_y + y0};
        auto spot = centroidWindow(view, options.estimator, estimator_options);
        if (!spot) {
            ++result.rejected_components;
            continue;
        }
        const bool duplicate = std::any_of(result.spots.begin(), result.spots.end(), [&](const SpotMeasurement &s) {
            return std::hypot(s.x_px - spot->x_px, s.y_px - spot->y_px) < options.duplicate_distance_px;
        });
        if (duplicate) {
            ++result.rejected_components;
            continue;
        }
        spot->flags |= flags;
        if (comp.max_raw >= options.saturation_adu) {
            spot->saturated = true;
            spot->flags |= kSpotSaturated;
        }
        result.spots.push_back(*spot);
    }
    std::stable_sort(result.spots.begin(), result.spots.end(),
                     [](const SpotMeasurement &a, const SpotMeasurement &b) { return a.energy_adu > b.energy_adu; });
    return result;
}

} // namespace starbench
