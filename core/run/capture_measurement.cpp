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

std::optional<hal::ReportedStar> reportedStarIn(const hal::ReportedStars &reported, double x_px, double y_px,
                                                int side_px)
{
    const hal::PixelWindow w = windowCentredOn(x_px, y_px, side_px);
    // Pixel centres are integers, so the window covers [x - 0.5, x + width - 0.5).
    const double left = w.x - 0.5, right = w.x + w.width - 0.5, top = w.y - 0.5, bottom = w.y + w.height - 0.5;
    const double centre_x = w.x + (w.width - 1) / 2.0, centre_y = w.y + (w.height - 1) / 2.0;
    std::optional<hal::ReportedStar> nearest;
    double nearest_sq = 0.0;
    for (const hal::ReportedStar &s : reported.stars) {
        if (!(s.x_px >= left && s.x_px < right && s.y_px >= top && s.y_px < bottom))
            continue;  // also a NaN
        const double d_sq = (s.x_px - centre_x) * (s.x_px - centre_x) + (s.y_px - centre_y) * (s.y_px - centre_y);
        if (!nearest || d_sq < nearest_sq) {
            nearest = s;
            nearest_sq = d_sq;
        }
    }
    return nearest;
}

CaptureRecord reportedCapture(const hal::ReportedStars &reported, double x_px, double y_px, int side_px,
                              int detector_width_px, int detector_height_px)
{
    CaptureRecord record;
    record.timestamp_s = reported.timestamp_s;
    record.frame_sequence = reported.sequence;
    record.flags = kCaptureReported;
    record.x_px = kNaN;
    record.y_px = kNaN;
    const hal::PixelWindow w = windowCentredOn(x_px, y_px, side_px);
    if (w.x < 0 || w.y < 0 || w.x + w.width > detector_width_px || w.y + w.height > detector_height_px)
        record.flags |= kCaptureEdge;
    if (const std::optional<hal::ReportedStar> star = reportedStarIn(reported, x_px, y_px, side_px)) {
        record.x_px = star->x_px;
        record.y_px = star->y_px;
    } else {
        record.flags |= kCaptureLost;
    }
    if (reported.truth) {
        const hal::FrameTruth &t = *reported.truth;
        record.truth = CaptureTruthRecord{t.star_visible ? t.star_x_px : kNaN, t.star_visible ? t.star_y_px : kNaN,
                                          t.table_rotation_deg, t.table_tilt_deg};
    }
    return record;
}

} // namespace starbench
