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

// The reported star nearest the centre of the side x side window centred on the pixel
// nearest (x_px, y_px), among those inside that window; nothing when none is.
std::optional<hal::ReportedStar> reportedStarIn(const hal::ReportedStars &reported, double x_px, double y_px,
                                                int side_px);

// One capture from the centroids the sensor reported for an output: the star in the
// `side_px` window centred on (x_px, y_px), flagged reported (kCaptureReported), with the
// output's time, sequence and truth. No star in the window: a lost capture (NaN). A window
// reaching past the detector (`detector_width_px` x `detector_height_px`) is flagged edge,
// as a clipped frame is. Energy, peak and SNR are 0: the sensor does not report them.
CaptureRecord reportedCapture(const hal::ReportedStars &reported, double x_px, double y_px, int side_px,
                              int detector_width_px, int detector_height_px);

} // namespace starbench
