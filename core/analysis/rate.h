#pragma once

#include "core/analysis/confidence.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace starbench {

// Accuracy under angular rate (extends the method: docs/METHOD-NOTES.md, "Angular rate").
// The table turns at constant rates; each capture's centroid is compared with where the
// table's readback at the capture's time tag puts the star. A sensor whose time tags run
// late (or whose output lags) is compared with where the table was later: the error
// along the star's motion grows with the rate, and its slope is the lag.

// One capture of a sweep: its error (measured minus expected from the readback at its time
// tag) in arcsec on the detector's axes, and where along the sweep the table was.
struct RateCapture {
    bool valid = false;  // a star was found (the tracking held)
    double error_x_arcsec = std::numeric_limits<double>::quiet_NaN();
    double error_y_arcsec = std::numeric_limits<double>::quiet_NaN();
    double along_deg = std::numeric_limits<double>::quiet_NaN();  // readback along the sweep
};

// One sweep: a crossing of the field at one rate about one axis.
struct RateSweepData {
    double rate_deg_s = 0.0;    // the rate each turning axis held
    std::string axis;           // "azimuth", "tilt", "both"
    // The star's motion on the detector: its unit direction (detector x, y) and its speed
    // in arcsec/s (the rate for one axis; both axes turn the line of sight faster).
    double direction_x = 1.0;
    double direction_y = 0.0;
    double star_speed_arcsec_s = 0.0;
    std::vector<RateCapture> captures;
};

struct RateOptions {
    double tracking_threshold = 0.5;  // tracking is lost where the valid share falls below this
    double confidence_level = 0.95;   // of the lag's interval
};

// One rate about one axis, over its sweeps.
struct RateAtAxis {
    double rate_deg_s = 0.0;
    std::string axis;
    int samples = 0;
    int valid = 0;
    double valid_share = 0.0;
    // The mean error of the valid captures on the detector's axes and along the star's
    // motion (positive: the measured star behind the readback's, a lag), arcsec.
    double mean_x_arcsec = std::numeric_limits<double>::quiet_NaN();
    double mean_y_arcsec = std::numeric_limits<double>::quiet_NaN();
    double mean_lag_arcsec = std::numeric_limits<double>::quiet_NaN();
    // 3 sigma of the residuals about a line fitted to each sweep's errors against its
    // position along the sweep (the fitted motion), pooled over the sweeps; NaN with too few.
    double noise_x_arcsec = std::numeric_limits<double>::quiet_NaN();
    double noise_y_arcsec = std::numeric_limits<double>::quiet_NaN();
    double noise_degrees_of_freedom = 0.0;
};

// Where tracking is lost about one axis.
struct RateTrackingLoss {
    std::string axis;
    // The rate where the valid share first falls below the threshold, interpolated
    // linearly in the share between the rates either side; absent when it never falls.
    std::optional<double> rate_deg_s;
    std::string note;  // "not lost up to 5 deg/s", "lost at the slowest rate, 0.05 deg/s"
};

struct RateResult {
    std::vector<RateAtAxis> rates;  // by axis (first seen), then rate ascending
    // The lag as a time offset: the least-squares slope of the error along the motion
    // against the star's speed, with a static bias per axis fitted beside it, over every
    // valid capture; positive: the time tags late. NaN with too few captures or rates.
    double lag_ms = std::numeric_limits<double>::quiet_NaN();
    ConfidenceInterval lag_interval_ms;  // Student t on the slope's standard error
    double lag_degrees_of_freedom = 0.0;
    std::vector<RateTrackingLoss> tracking;  // one per axis
    // The lowest rate at which tracking is lost about any axis; absent when it never is.
    std::optional<double> tracking_loss_deg_s;
    double tracking_threshold = 0.5;
    std::vector<std::string> notes;
};

// The analysis. Throws std::invalid_argument for no sweeps, a sweep with no captures, a
// non-positive or non-finite rate or star speed, a direction that is not a unit vector, a
// valid capture with a non-finite error, or options outside (0, 1).
RateResult analyseRate(const std::vector<RateSweepData> &sweeps, const RateOptions &options = {});

} // namespace starbench
