#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_result.h"
#include "core/run/runner.h"
#include "core/session/session_store.h"
#include "ui/reviewer/session_timeline.h"

#include <QString>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starbench::ui {

// Everything the reviewer shows of one session, read in one go (off the UI thread) so
// the view needs no connection to the file. A plain value: shared between threads as a
// shared_ptr to const.
struct ReviewedSession {
    QString path;
    int schema_version = 0;
    SessionHeader header;
    SessionIntegrity integrity;
    std::vector<StepOutcome> steps;
    std::vector<EnvironmentRecord> environment;
    std::vector<EventRecord> events;
    std::vector<AnalysisRecord> analyses;
    std::optional<LabLimits> lab_limits;  // from the run options, when readable
    SpecificationLimits limits;           // of the latest stored analysis's checks
    AnalysisOptions options;              // of `result`
    std::optional<CampaignResult> result; // the analysis of the raw data
    // The centroids of every te-single position of `result` (lost captures left out),
    // for the deviation scatter.
    std::vector<std::vector<CentroidSample>> te_centroids;
    QString analysis_error;               // why there is no result
    SessionTimeline timeline;             // steps, parts, pauses, faults, events and lab readings

    // Closed with a matching digest: the data can be trusted.
    bool trustworthy() const { return integrity.closed && integrity.verified; }
};

// The outcome of a background load or analysis: a value, or the error that stopped it.
template <typename T>
struct ReviewOutcome {
    std::shared_ptr<const T> value;
    QString error;
};

// Opens `path` read-only, verifies its integrity and reads it, then analyses its raw
// data with `options` against the limits its latest stored analysis was checked with.
// The figures are those `starbench analyze` gives with the same options. Never throws:
// a file that cannot be opened comes back as an error; an analysis that fails leaves
// `result` empty with `analysis_error` set. Runs on any thread.
ReviewOutcome<ReviewedSession> loadSessionForReview(const QString &path, const AnalysisOptions &options = {});

// Analyses `path` again with other options (the same limits as `reference`).
ReviewOutcome<CampaignResult> reanalyseSession(const QString &path, const AnalysisOptions &options,
                                               const SpecificationLimits &limits);

// Adds `result` to the analyses of the session at `path`, as `starbench analyze --save`
// does (the options by name, the result JSON); the raw data is not touched. Refuses a
// session whose integrity check failed. Returns the new analysis id; throws
// SessionError or std::invalid_argument naming what was wrong.
int saveAnalysisToSession(const QString &path, const CampaignResult &result);

// The limits the checks of a stored result were made against.
SpecificationLimits limitsOfLatestAnalysis(const std::vector<AnalysisRecord> &analyses);

// Applies "name=value" assignments to default options; throws std::invalid_argument
// naming the option that is wrong.
AnalysisOptions analysisOptionsFrom(const std::vector<std::pair<std::string, std::string>> &assignments);

// The integrity as one sentence for a banner: "Raw data VERIFIED (SHA-256 ...)",
// "Raw data NOT VERIFIED: <problem>", "Session OPEN: ...".
QString integrityBannerText(const SessionIntegrity &integrity);

// Min, mean and max of one quantity of the environment log.
struct EnvironmentStatistic {
    double min = 0.0;
    double mean = 0.0;
    double max = 0.0;
};
struct EnvironmentSummary {
    int readings = 0;
    int out_of_range = 0;
    double span_s = 0.0;
    EnvironmentStatistic temperature_c, relative_humidity_pct, pressure_hpa, sensor_temperature_c;
};
EnvironmentSummary summariseEnvironment(const std::vector<EnvironmentRecord> &readings);

} // namespace starbench::ui
