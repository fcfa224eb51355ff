#pragma once

#include "core/analysis/temporal_error.h"
#include "core/geometry/camera_model.h"
#include "hal/api/star_sensor.h"
#include "hal/api/turntable.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

namespace starbench {

struct SingleStarTeRunConfig {
    int position_count = 10;             // N: turntable positions, uniform over the field
    int captures_per_position = 50;      // K: centroids per position
    int window_px = 15;                  // side of the centroiding window
    int acquisition_window_px = 64;      // side of the window that first finds the star
    double field_fraction = 0.8;         // positions lie in this central part of the detector
    std::uint64_t seed = 1;              // for the positions
    std::chrono::milliseconds move_timeout{60000};
};

struct PositionRecord {
    hal::TurntablePosition commanded;
    double expected_x_px = 0.0;  // where the nominal camera model puts the star
    double expected_y_px = 0.0;
    std::vector<CentroidSample> centroids;
    int lost_captures = 0;       // captures with no spot above the threshold
};

struct SingleStarTeRunResult {
    std::vector<PositionRecord> positions;
    SingleStarTemporalError temporal_error;
    double pixel_angle_arcsec = 0.0;
};

// Progress: positions finished so far, of the total.
using RunProgress = std::function<void(int done, int total)>;

// The single-star temporal-error test (method 1.2) on a bench: for each of N random
// positions, move the table so the star lands there, wait until the table stops, find the
// spot in an acquisition window, then take K windowed captures centred on it and
// centroid each one. Throws hal::DeviceFault from the devices and std::invalid_argument
// for a bad configuration or a position where the star was never found.
SingleStarTeRunResult runSingleStarTemporalError(hal::Turntable &turntable, hal::StarSensor &sensor,
                                                 const SingleStarTeRunConfig &config,
                                                 const RunProgress &progress = {});

} // namespace starbench
