#pragma once

#include "core/analysis/temporal_error.h"

#include <limits>
#include <span>
#include <vector>

namespace starbench {

// One visit of a part's drift reference: the star at one fixed table position, revisited
// every K points of the part (docs/PLANS.md). Between visits the bench's drift (the focal
// plane moving with temperature, the table's slow wander) is what changes its centroid.
struct DriftVisit {
    double time_s = 0.0;                                                     // bench clock
    double sensor_temperature_c = std::numeric_limits<double>::quiet_NaN();  // NaN: not recorded
    CentroidSample mean_px;                                                  // of its usable centroids
};

// The least-squares slope of one axis's reference centroid against one variable (time or
// sensor temperature), with its standard error; absent when the variable does not vary or
// fewer than 3 visits carry it.
struct DriftSlope {
    bool estimated = false;
    double px_per_unit = 0.0;
    double standard_error = 0.0;
};

struct DriftAxisSummary {
    double span_px = 0.0;     // max - min of the visits' centroids
    DriftSlope per_hour;      // px per hour of bench time
    DriftSlope per_celsius;   // px per degree Celsius of sensor temperature
};

// The drift of one part as its reference visits measured it. The drift taken out of a
// point measured at time t is offsetAt(t): linear between the two visits around t, held
// before the first and after the last. It assumes only that the drift is slow against the
// interval between visits, whatever its cause; the slopes against time and temperature
// are fitted each alone, to attribute it, and are not used to remove it.
class DriftModel {
public:
    // Throws std::invalid_argument for fewer than 2 visits, a non-finite time or centroid,
    // or times that do not increase strictly.
    explicit DriftModel(std::vector<DriftVisit> visits);

    // The reference centroid at `time_s`, interpolated as above, minus the first visit's.
    CentroidSample offsetAt(double time_s) const;
    // The mean of offsetAt over the times: subtracting offsetAt(t) - meanOffset(times)
    // takes the drift out without moving the mean of the points (so the bias stays).
    CentroidSample meanOffset(std::span<const double> times_s) const;

    const std::vector<DriftVisit> &visits() const { return visits_; }
    DriftAxisSummary x() const { return summary(0); }
    DriftAxisSummary y() const { return summary(1); }

private:
    DriftAxisSummary summary(int axis) const;
    std::vector<DriftVisit> visits_;
};

// The least-squares slope of `y` against `x` with its standard error (n - 2 degrees of
// freedom); not estimated for fewer than 3 finite pairs or an `x` that does not vary.
DriftSlope fitSlope(std::span<const double> x, std::span<const double> y);

// Pearson's correlation of two equally long series; 0 when either does not vary.
// Throws std::invalid_argument for lengths that differ.
double correlation(std::span<const double> a, std::span<const double> b);

} // namespace starbench
