#pragma once

#include "core/session/session_records.h"
#include "core/spots/centroid_estimators.h"
#include "hal/api/star_sensor.h"

#include <optional>

namespace starbench {

// The side x side window centred on the pixel nearest (x_px, y_px).
hal::PixelWindow windowCentredOn(double x_px, double y_px, int side_px);

// The frame's pixels as a view in detector coordinates. Throws hal::DeviceFault when the
// frame does not hold region.width * region.height pixels.
ImageView16 viewOfFrame(const hal::Frame &frame);

// Finds the star in an acquisition frame: the thresholded centre of gravity of the
// brightest connected spot, or nothing when no spot reaches options.min_snr.
std::optional<SpotMeasurement> findStarInFrame(const hal::Frame &frame, const EstimatorOptions &options);

// One windowed capture measured with `estimator`: centroid, energy, peak, SNR, the
// lost / saturated / edge flags, the frame's time, sequence and truth, and (when
// keep_pixels) the window image. `requested` is the window asked for: a frame clipped by
// the detector's edge is flagged edge. A lost capture has NaN coordinates.
CaptureRecord measureCapture(const hal::Frame &frame, const hal::PixelWindow &requested, CentroidEstimator estimator,
                             const EstimatorOptions &options, bool keep_pixels);

} // namespace starbench
