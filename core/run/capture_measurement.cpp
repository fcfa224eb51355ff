#include "core/run/capture_measurement.h"

#include "hal/api/device_fault.h"

#include <cmath>
#include <limits>
#include <string>

namespace starbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool sameRegion(const hal::PixelWindow &a, const hal::PixelWindow &b)
{
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

// The smallest window each estimator accepts (centroid_estimators.h).
int minimumSidePx(CentroidEstimator estimator)
{
    return estimator == CentroidEstimator::GaussianFit ? 5 : 3;
}

} // namespace

hal::PixelWindow windowCentredOn(double x_px, double y_px, int side_px)
{
    return {static_cast<int>(std::lround(x_px)) - side_px / 2, static_cast<int>(std::lround(y_px)) - side_px / 2,
            side_px, side_px};
}

ImageView16 viewOfFrame(const hal::Frame &frame)
{
    const hal::PixelWindow &r = frame.region;
    if (r.width < 0 || r.height < 0
        || frame.pixels.size() != static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height))
        throw hal::DeviceFault("star sensor returned " + std::to_string(frame.pixels.size()) + " pixels for a "
                               + std::to_string(r.width) + " x " + std::to_string(r.height) + " window");
    return {frame.pixels.data(), r.width, r.height, r.width, r.x, r.y};
}

std::optional<SpotMeasurement> findStarInFrame(const hal::Frame &frame, const EstimatorOptions &options)
{
    const ImageView16 view = viewOfFrame(frame);
    if (view.width < 3 || view.height < 3)
        return std::nullopt;
    return centroidThresholdedCog(view, cogOptionsOf(options));
}

CaptureRecord measureCapture(const hal::Frame &frame, const hal::PixelWindow &requested, CentroidEstimator estimator,
                             const EstimatorOptions &options, bool keep_pixels)
{
    const ImageView16 view = viewOfFrame(frame);
    CaptureRecord record;
    record.timestamp_s = frame.timestamp_s;
    record.frame_sequence = frame.sequence;
    record.x_px = kNaN;
    record.y_px = kNaN;
    if (!sameRegion(frame.region, requested))
        record.flags |= kCaptureEdge;

    const int min_side = minimumSidePx(estimator);
    const std::optional<SpotMeasurement> spot = view.width >= min_side && view.height >= min_side
                                                    ? centroidWindow(view, estimator, options)
                                                    : std::nullopt;
    if (spot) {
        record.x_px = spot->x_px;
        record.y_px = spot->y_px;
        record.energy_adu = spot->energy_adu;
        record.peak_adu = spot->peak_adu;
        record.snr = spot->snr;
        if (spot->saturated || (spot->flags & kSpotSaturated))
            record.flags |= kCaptureSaturated;
        if (spot->flags & kSpotTouchesEdge)
            record.flags |= kCaptureEdge;
    } else {
        record.flags |= kCaptureLost;
    }

    if (frame.truth) {
        const hal::FrameTruth &t = *frame.truth;
        record.truth = CaptureTruthRecord{t.star_visible ? t.star_x_px : kNaN, t.star_visible ? t.star_y_px : kNaN,
                                          t.table_rotation_deg, t.table_tilt_deg};
    }
    if (keep_pixels) {
        record.window_x = frame.region.x;
        record.window_y = frame.region.y;
        record.window_width = frame.region.width;
        record.window_height = frame.region.height;
        record.window_pixels = frame.pixels;
    }
    return record;
}

} // namespace starbench
