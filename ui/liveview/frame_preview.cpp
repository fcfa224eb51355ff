#include "ui/liveview/frame_preview.h"

#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

ImageView16 viewOf(const hal::Frame &frame)
{
    return {frame.pixels.data(), frame.region.width, frame.region.height, frame.region.width,
            frame.region.x, frame.region.y};
}

QImage stretchTo8Bit(const std::vector<std::uint16_t> &values, int width, int height, Stretch stretch)
{
    QImage image(width, height, QImage::Format_Grayscale8);
    if (values.empty())
        return image;
    const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
    const double lo = *lo_it;
    const double span = std::max(1.0, static_cast<double>(*hi_it) - lo);
    const double log_span = std::log1p(span);
    for (int r = 0; r < height; ++r) {
        uchar *line = image.scanLine(r);
        for (int c = 0; c < width; ++c) {
            const double v = values[static_cast<std::size_t>(r * width + c)] - lo;
            const double t = stretch == Stretch::Log ? std::log1p(v) / log_span : v / span;
            line[c] = static_cast<uchar>(std::clamp(t * 255.0, 0.0, 255.0));
        }
    }
    return image;
}

} // namespace

QImage makePreview(const hal::Frame &frame, int factor, Stretch stretch)
{
    factor = std::max(factor, 1);
    const int w = frame.region.width / factor;
    const int h = frame.region.height / factor;
    std::vector<std::uint16_t> reduced(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (int r = 0; r < h * factor; ++r) {
        const std::uint16_t *src = frame.pixels.data() + static_cast<std::size_t>(r) * frame.region.width;
        std::uint16_t *dst = reduced.data() + static_cast<std::size_t>(r / factor) * w;
        for (int c = 0; c < w * factor; ++c)
            dst[c / factor] = std::max(dst[c / factor], src[c]);
    }
    return stretchTo8Bit(reduced, w, h, stretch);
}

LiveFrame processFrame(const hal::Frame &frame, int preview_max_px, int window_px, Stretch stretch)
{
    LiveFrame live;
    live.sequence = frame.sequence;
    live.timestamp_s = frame.timestamp_s;
    live.detector = frame.region;
    live.preview_factor = std::max(1, (std::max(frame.region.width, frame.region.height) + preview_max_px - 1)
                                          / preview_max_px);
    live.preview = makePreview(frame, live.preview_factor, stretch);
    if (frame.pixels.empty())
        return live;

    const ImageView16 full = viewOf(frame);
    const PixelLocation peak = findBrightestPixel(full);
    const int x0 = std::clamp(peak.x - window_px / 2, frame.region.x, frame.region.x + frame.region.width - window_px);
    const int y0 = std::clamp(peak.y - window_px / 2, frame.region.y, frame.region.y + frame.region.height - window_px);
    live.zoom_region = {x0, y0, window_px, window_px};
    const ImageView16 window{full.pixels + (y0 - frame.region.y) * full.stride_px + (x0 - frame.region.x),
                             window_px, window_px, full.stride_px, x0, y0};
    live.spot = centroidThresholdedCog(window);

    std::vector<std::uint16_t> zoom_values;
    zoom_values.reserve(static_cast<std::size_t>(window_px * window_px));
    for (int r = 0; r < window_px; ++r)
        for (int c = 0; c < window_px; ++c)
            zoom_values.push_back(window.at(c, r));
    live.zoom = stretchTo8Bit(zoom_values, window_px, window_px, Stretch::Linear);
    return live;
}

} // namespace starbench::ui
