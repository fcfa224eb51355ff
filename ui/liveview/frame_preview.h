#pragma once

#include "core/spots/window_centroid.h"
#include "hal/api/star_sensor.h"

#include <QImage>
#include <QString>
#include <optional>

namespace starbench::ui {

enum class Stretch { Linear, Log };

// What the live view shows of one captured frame. Built off the UI thread.
struct LiveFrame {
    QImage preview;          // whole frame, reduced by `preview_factor` (max of each block)
    int preview_factor = 1;
    QImage zoom;             // the window around the star, one image pixel per detector pixel
    hal::PixelWindow zoom_region;
    std::optional<SpotMeasurement> spot;
    hal::PixelWindow detector;  // the full detector
    std::uint64_t sequence = 0;
    double timestamp_s = 0.0;
    QString error;              // empty unless the capture failed
};

// Reduces a full frame for display: each preview pixel is the maximum of a
// factor x factor block, so a one-pixel star stays visible; then stretched to 8 bits
// between the frame's lowest and highest reduced values.
QImage makePreview(const hal::Frame &frame, int factor, Stretch stretch);

// Finds the brightest pixel, centroids a window of `window_px` around it, and builds the
// preview and zoom images.
LiveFrame processFrame(const hal::Frame &frame, int preview_max_px, int window_px, Stretch stretch);

} // namespace starbench::ui
