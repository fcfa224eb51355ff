#pragma once

#include "core/campaign/campaign_result.h"
#include "core/plan/plan.h"
#include "core/session/session_store.h"
#include "core/units/pixel_scale.h"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace starbench {

// The captures of one step reduced, as they are read, to what the part analyses use:
// about 16 bytes a capture instead of a whole record and its window image.
struct StepCentroids {
    std::vector<CentroidSample> usable;  // the captures neither lost nor NaN, in capture order
    int recorded = 0;                    // captures recorded, lost ones included
    int saturated = 0;                   // of the usable ones, flagged saturated
    double usable_energy_adu = 0.0;      // sum over the usable ones, in capture order
    // The table's readback with each usable capture (NaN where the table reported none),
    // kept only where the analysis takes the table's motion out capture by capture.
    std::vector<hal::TurntablePosition> usable_readback;
    // Sums over the usable captures whose readback is finite: their mean is the step's
    // recorded position.
    double readback_rotation_sum_deg = 0.0;
    double readback_tilt_sum_deg = 0.0;
    int readback_count = 0;
    // Over the usable captures with a finite time: their mean is when the step measured.
    double timestamp_sum_s = 0.0;
    int timestamp_count = 0;
    // The first and last of those times (NaN with none): the span the captures took.
    double first_timestamp_s = std::numeric_limits<double>::quiet_NaN();
    double last_timestamp_s = std::numeric_limits<double>::quiet_NaN();

    void add(double x_px, double y_px, double energy_adu, std::uint32_t flags, double readback_rotation_deg,
             double readback_tilt_deg, double timestamp_s, bool keep_readback);
    // The mean mid-exposure time of the usable captures; NaN when none has a time.
    double meanTimeS() const;
    int lost() const { return recorded - static_cast<int>(usable.size()); }
    // The mean readback over the usable captures, or nothing when none has one.
    std::optional<hal::TurntablePosition> meanReadback() const;
    static StepCentroids of(std::span<const CaptureCentroid> captures, bool keep_readback = false);
    static StepCentroids of(const std::vector<CaptureRecord> &captures, bool keep_readback = false);
};

// A session's raw data as the part analyses use it: the plan's steps with their outcome
// and their reduced captures, by step.
struct SessionData {
    Plan plan;
    int schema_version = 0;                   // of the session file (3: readback with each capture)
    std::map<int, StepOutcome> outcomes;      // by step index
    std::map<int, StepCentroids> captures;    // by step index
    std::vector<AttitudeRecord> attitudes;
    std::vector<EnvironmentRecord> environment;  // by time

    // Reads the session one step at a time (Session::forEachStepCentroids): memory grows
    // with the usable centroids, never with whole records.
    static SessionData load(const Session &session, Plan plan);
    // The steps of one part that ran to completion, in plan order; the others are noted.
    std::vector<const PlanStep *> doneSteps(Procedure part, std::vector<std::string> &notes) const;
    // Planned and done steps of every part of the plan, in plan order.
    std::vector<PartCompleteness> completeness() const;
};

PixelScale pixelScaleOf(const PlanInstrument &instrument);

// Numbers a part's field positions in the order its steps first reach them, a position
// being a step's expected pixel (equal to 1e-6 px): the sensitivity ladder's rungs and the
// thermal profile's plateaus come back to the same few.
class FieldPositions {
public:
    int indexOf(const PlanStep &step);

private:
    std::vector<std::pair<double, double>> pixels_;
};

// Each fills its part of `result` (and its notes); throws std::invalid_argument naming the
// part when its data cannot support the analysis.
void analyseTeSinglePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseTeStaticPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseHsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseLsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseSensitivityPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseRatePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
void analyseThermalPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result);
// The same, moving the LSFE centroids out of `data` instead of copying them.
void analyseLsfePart(SessionData &&data, const AnalysisOptions &options, CampaignResult &result);

} // namespace starbench
