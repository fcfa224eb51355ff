#pragma once

#include "core/spots/spot_measurement.h"
#include "core/spots/star_profile.h"
#include "hal/api/star_sensor.h"
#include "ui/liveview/display_levels.h"
#include "ui/liveview/display_stretch.h"

#include <QImage>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace starbench::ui {

// What the live view shows of one captured frame. Built off the UI thread.
struct LiveFrame {
    QImage preview;          // whole frame, reduced by `preview_factor` (max of each block), stretched
    int preview_factor = 1;
    QImage zoom;             // the window around the star, one image pixel per detector pixel, stretched
    hal::PixelWindow zoom_region;
    // The star the zoom follows (the brightest detected spot), measured with the
    // thresholded centre of gravity: x, y, energy (ADU above the background), peak, SNR,
    // and saturated when a raw spot pixel reached the sensor's saturation_adu.
    std::optional<SpotMeasurement> spot;
    std::vector<SpotMeasurement> spots;  // every spot detected on the full frame, brightest first
    // Raw ADU along the zoom window's row and column through the star's centroid
    // (through the brightest pixel when no star is found); x_profile[i] is the pixel at
    // column zoom_region.x + i, y_profile[j] the one at row zoom_region.y + j.
    std::vector<double> x_profile_adu;
    std::vector<double> y_profile_adu;
    double background_adu = 0.0;  // the frame's background level (detection's sparse median)
    StarProfileMetrics profile;   // FWHM, HFD and peak of the star in the zoom window (invalid without a star)
    FrameHistogram histogram;     // of the full frame (display_levels.h)
    DisplayLevels levels;         // black and white of the preview and the zoom
    Stretch stretch = Stretch::Log;  // the stretch they were made with
    // The captured frame itself, shared (no copy), for a full-resolution view and "save as FITS".
    std::shared_ptr<const hal::Frame> raw;
    hal::PixelWindow detector;    // the captured region (the full detector for captureFull)
    std::uint64_t sequence = 0;
    double timestamp_s = 0.0;
    double capture_ms = 0.0;      // wall time of the capture call (exposure and rendering)
    double process_ms = 0.0;      // wall time of processFrame
    QString error;                // empty unless the capture failed
};

struct LiveOptions {
    int preview_max_px = 512;             // the preview's larger side at most this
    int zoom_window_px = 21;              // odd, at least 5
    Stretch stretch = Stretch::Log;
    LevelsChoice levels;                  // Full: each image between its own lowest and highest values
    std::uint16_t saturation_adu = 65535; // the sensor's (SensorInfo::saturation_adu)
    double gain_e_per_adu = 1.0;          // for the shot noise in the SNR
};

// Buffers processFrame reuses from one frame to the next, so a steady stream of frames
// allocates only the images it hands out. One per worker (one frame in flight at a time).
struct LiveBuffers {
    std::vector<std::uint16_t> reduced;
    std::vector<std::uint16_t> zoom;
    DisplayStretcher preview_stretcher;
    DisplayStretcher zoom_stretcher;
    std::vector<std::uint32_t> histogram_scratch;
};

// Reduces a frame for display: each output pixel is the maximum of a factor x factor
// block, so a one-pixel star stays visible. Writes (width / factor) x (height / factor)
// values to `out`; the last partial blocks are dropped.
void reduceByBlockMax(const hal::Frame &frame, int factor, std::vector<std::uint16_t> &out);

// The reduced frame, stretched (display_stretch.h) between its lowest and highest values.
QImage makePreview(const hal::Frame &frame, int factor, Stretch stretch);

// The live view of one frame: the reduced and stretched preview, the spots detected on
// the full frame (core/spots detectSpots, thresholded CoG in each window), the zoom
// window around the brightest spot (or the brightest pixel) with its profiles.
// Throws std::invalid_argument naming the option or the frame size that is wrong.
LiveFrame processFrame(const hal::Frame &frame, const LiveOptions &options, LiveBuffers &buffers);
LiveFrame processFrame(const hal::Frame &frame, const LiveOptions &options = {});

} // namespace starbench::ui
