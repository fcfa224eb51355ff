#include "ui/liveview/frame_preview.h"

#include "core/spots/detection.h"
#include "core/spots/window_centroid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace starbench::ui {
namespace {

void validate(const hal::Frame &frame, const LiveOptions &options)
{
    if (options.zoom_window_px < 5 || options.zoom_window_px % 2 == 0)
        throw std::invalid_argument("live view: zoom_window_px must be odd and at least 5, got "
                                    + std::to_string(options.zoom_window_px));
    if (options.preview_max_px < 16)
        throw std::invalid_argument("live view: preview_max_px must be at least 16, got "
                                    + std::to_string(options.preview_max_px));
    if (!(options.gain_e_per_adu > 0.0) || !std::isfinite(options.gain_e_per_adu))
        throw std::invalid_argument("live view: gain_e_per_adu must be a positive number");
    const hal::PixelWindow &r = frame.region;
    if (r.width < 0 || r.height < 0
        || frame.pixels.size() != static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height))
        throw std::invalid_argument("live view: frame of " + std::to_string(r.width) + " x " + std::to_string(r.height)
                                    + " px carries " + std::to_string(frame.pixels.size()) + " pixels");
}

ImageView16 viewOf(const hal::Frame &frame)
{
    return {frame.pixels.data(), frame.region.width, frame.region.height, frame.region.width,
            frame.region.x, frame.region.y};
}

// The brightest spot of the full frame, measured with the thresholded CoG; saturation is
// judged on the raw pixels against the sensor's level.
DetectionResult detect(const ImageView16 &full, const LiveOptions &options)
{
    DetectionOptions detection;
    detection.estimator = CentroidEstimator::ThresholdedCog;
    detection.saturation_adu = options.saturation_adu;
    detection.estimator_options.gain_e_per_adu = options.gain_e_per_adu;
    if (full.width < detection.window_px || full.height < detection.window_px)
        return {};
    return detectSpots(full, detection);
}

} // namespace

void reduceByBlockMax(const hal::Frame &frame, int factor, std::vector<std::uint16_t> &out)
{
    factor = std::max(factor, 1);
    const int width = frame.region.width;
    const int w = width / factor;
    const int h = frame.region.height / factor;
    out.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (int br = 0; br < h; ++br) {
        std::uint16_t *dst = out.data() + static_cast<std::size_t>(br) * static_cast<std::size_t>(w);
        for (int k = 0; k < factor; ++k) {
            const std::uint16_t *src =
                frame.pixels.data() + static_cast<std::size_t>(br * factor + k) * static_cast<std::size_t>(width);
            for (int bc = 0; bc < w; ++bc) {
                const std::uint16_t *block = src + static_cast<std::ptrdiff_t>(bc) * factor;
                std::uint16_t m = dst[bc];
                for (int j = 0; j < factor; ++j)
                    m = std::max(m, block[j]);
                dst[bc] = m;
            }
        }
    }
}

QImage makePreview(const hal::Frame &frame, int factor, Stretch stretch)
{
    std::vector<std::uint16_t> reduced;
    reduceByBlockMax(frame, factor, reduced);
    factor = std::max(factor, 1);
    DisplayStretcher stretcher;
    return stretcher.stretch(reduced.data(), frame.region.width / factor, frame.region.height / factor, stretch);
}

LiveFrame processFrame(const hal::Frame &frame, const LiveOptions &options, LiveBuffers &buffers)
{
    validate(frame, options);
    LiveFrame live;
    live.sequence = frame.sequence;
    live.timestamp_s = frame.timestamp_s;
    live.detector = frame.region;
    live.stretch = options.stretch;
    const int longest_px = std::max(frame.region.width, frame.region.height);
    live.preview_factor = std::max(1, (longest_px + options.preview_max_px - 1) / options.preview_max_px);
    reduceByBlockMax(frame, live.preview_factor, buffers.reduced);
    if (frame.pixels.empty()) {
        live.preview = buffers.preview_stretcher.stretch(buffers.reduced.data(), frame.region.width / live.preview_factor,
                                                         frame.region.height / live.preview_factor, options.stretch);
        return live;
    }
    // The reduced frame holds the frame's maximum (block maxima), the histogram its background.
    const auto [reduced_lo, reduced_hi] = buffers.reduced.empty()
                                              ? std::pair<std::uint16_t, std::uint16_t>{0, 0}
                                              : std::pair{*std::min_element(buffers.reduced.begin(), buffers.reduced.end()),
                                                          *std::max_element(buffers.reduced.begin(), buffers.reduced.end())};
    live.histogram = histogramOf(frame.pixels.data(), frame.region.width, frame.region.height,
                                 std::max(1, live.preview_factor), reduced_hi, buffers.histogram_scratch);
    live.levels = levelsFor(options.levels, live.histogram, reduced_lo, reduced_hi);
    const std::optional<DisplayLevels> levels =
        options.levels.mode == LevelsMode::Full ? std::nullopt : std::optional<DisplayLevels>(live.levels);
    live.preview = buffers.preview_stretcher.stretch(buffers.reduced.data(), frame.region.width / live.preview_factor,
                                                     frame.region.height / live.preview_factor, options.stretch, levels);

    const ImageView16 full = viewOf(frame);
    DetectionResult detected = detect(full, options);
    live.background_adu = detected.background_adu;
    live.spots = std::move(detected.spots);
    int centre_x = 0;
    int centre_y = 0;
    if (!live.spots.empty()) {
        live.spot = live.spots.front();
        centre_x = static_cast<int>(std::lround(live.spot->x_px));
        centre_y = static_cast<int>(std::lround(live.spot->y_px));
    } else {
        const PixelLocation peak = findBrightestPixel(full);
        centre_x = peak.x;
        centre_y = peak.y;
    }

    // The zoom window, clipped to the frame (a frame smaller than the window gives a smaller zoom).
    const int zoom_w = std::min(options.zoom_window_px, frame.region.width);
    const int zoom_h = std::min(options.zoom_window_px, frame.region.height);
    const int x0 = std::clamp(centre_x - zoom_w / 2, frame.region.x, frame.region.x + frame.region.width - zoom_w);
    const int y0 = std::clamp(centre_y - zoom_h / 2, frame.region.y, frame.region.y + frame.region.height - zoom_h);
    live.zoom_region = {x0, y0, zoom_w, zoom_h};
    buffers.zoom.resize(static_cast<std::size_t>(zoom_w) * static_cast<std::size_t>(zoom_h));
    for (int r = 0; r < zoom_h; ++r)
        for (int c = 0; c < zoom_w; ++c)
            buffers.zoom[static_cast<std::size_t>(r * zoom_w + c)] =
                full.at(x0 - frame.region.x + c, y0 - frame.region.y + r);
    live.zoom = buffers.zoom_stretcher.stretch(buffers.zoom.data(), zoom_w, zoom_h, options.stretch, levels);
    if (live.spot) {
        const ImageView16 zoom_view{buffers.zoom.data(), zoom_w, zoom_h, zoom_w, x0, y0};
        live.profile = measureStarProfile(zoom_view, live.spot->x_px, live.spot->y_px, live.spot->background_adu);
    }

    const int row = std::clamp(centre_y - y0, 0, zoom_h - 1);
    const int col = std::clamp(centre_x - x0, 0, zoom_w - 1);
    live.x_profile_adu.resize(static_cast<std::size_t>(zoom_w));
    live.y_profile_adu.resize(static_cast<std::size_t>(zoom_h));
    for (int c = 0; c < zoom_w; ++c)
        live.x_profile_adu[static_cast<std::size_t>(c)] = buffers.zoom[static_cast<std::size_t>(row * zoom_w + c)];
    for (int r = 0; r < zoom_h; ++r)
        live.y_profile_adu[static_cast<std::size_t>(r)] = buffers.zoom[static_cast<std::size_t>(r * zoom_w + col)];
    return live;
}

LiveFrame processFrame(const hal::Frame &frame, const LiveOptions &options)
{
    LiveBuffers buffers;
    return processFrame(frame, options, buffers);
}

} // namespace starbench::ui
