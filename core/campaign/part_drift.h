#pragma once

#include "core/campaign/campaign_parts.h"

#include <functional>
#include <map>
#include <vector>

namespace starbench {

// The drift of one part (HSFE or LSFE) from its reference visits, and what to subtract
// from each of its points' centroids to take it out (docs/METHOD-NOTES.md, "Drift").
struct PartDriftCorrection {
    PartDrift drift;
    std::vector<const PlanStep *> points;         // the part's done steps that are not visits
    std::map<int, CentroidSample> offset_px;      // by step index; empty unless drift.removed

    // The offset of one point, (0, 0) when the drift is not removed.
    CentroidSample offsetOf(int step_index) const;
    // `centroids` minus the point's offset.
    void apply(int step_index, std::vector<CentroidSample> &centroids) const;
};

// The pixel shift of a step's star by the table's deviation from its target, as the
// part's table reference sees it (zero for the commanded angles).
using TableShift = std::function<CentroidSample(const PlanStep &)>;

// Splits the part's done steps into points and reference visits, measures the drift from
// the visits (each visit's time is its step's finish on the bench clock, its sensor
// temperature the environment readings interpolated there, and its centroid less the
// table's shift), and states the lab's and the sensor's temperature range during the part.
// Adds its warnings to `notes`.
PartDriftCorrection measurePartDrift(const SessionData &data, Procedure part, const std::vector<const PlanStep *> &done,
                                     const DriftOptions &options, const TableShift &table_shift,
                                     std::vector<std::string> &notes);

// The bench time a step measured at: the mean mid-exposure time of its usable captures
// (when it finished, where none has a time).
double stepTimeS(const SessionData &data, int step_index);

// Adds to the LSFE's drift the correlation of the surface residuals with the points'
// times, and the warning when it is above the option's limit.
void addResidualTimeCorrelation(PartDrift &drift, const LsfeResult &lsfe, const std::vector<double> &times_s,
                                const DriftOptions &options, std::vector<std::string> &notes);

// One line for tables: "hsfe: 19 reference visits, drift taken out; X span 0.0123 arcsec,
// 0.0456 ± 0.0012 arcsec/h, 0.0300 ± 0.0010 arcsec/°C; Y ...; lab 0.21 °C, sensor 0.05 °C".
std::string driftSummary(const PartDrift &drift, double pixel_angle_arcsec);

} // namespace starbench
