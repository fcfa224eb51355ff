#pragma once

#include "core/analysis/bench_drift.h"
#include "core/analysis/error_budget.h"
#include "core/analysis/hsfe.h"
#include "core/analysis/lsfe.h"
#include "core/analysis/rate.h"
#include "core/analysis/sensitivity.h"
#include "core/analysis/thermal.h"
#include "core/analysis/static_temporal_error.h"
#include "core/analysis/temporal_error.h"
#include "core/campaign/star_layout.h"
#include "core/json/enum_names.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace starbench {

// The statistical level a reported figure is stated at. TE and HSFE are 3 sigma; the LSFE
// of formulas 8, 11 and 12 is a one-sigma statistic (and is reported at 3 sigma beside it);
// the combination under the paper's convention adds a 1-sigma LSFE to 3-sigma TE and HSFE
// (Mixed); a bias or a mean error angle is a mean, at no sigma level (Mean).
enum class SigmaLevel { One, Three, Mixed, Mean };

// "1sigma", "3sigma", "mixed", "mean": the result JSON's names, the one table
// sigmaLevelName and sigmaLevelFromName read.
inline constexpr json::EnumNames<SigmaLevel, 4> kSigmaLevelNames{{{
    {SigmaLevel::One, "1sigma"},
    {SigmaLevel::Three, "3sigma"},
    {SigmaLevel::Mixed, "mixed"},
    {SigmaLevel::Mean, "mean"},
}}};
const char *sigmaLevelName(SigmaLevel level);
// "1σ", "3σ", "mixed", "mean": for tables.
const char *sigmaLevelSymbol(SigmaLevel level);
// The inverse of sigmaLevelName; throws std::invalid_argument "sigma level: expected one
// of 1sigma, 3sigma, mixed, mean, got \"NAME\"" for another name.
SigmaLevel sigmaLevelFromName(const std::string &name);

// At which level formula 14 adds its terms. AllThreeSigma (the default): TE, HSFE and the
// LSFE at 3 sigma (3 x the LSFE of formula 12), so the single-star and N-star figures are
// 3 sigma. Paper: the LSFE as formula 12 gives it (1 sigma) added to the 3-sigma TE and
// HSFE, as the paper's 2.37" / 2.48" are; the combined figures are then Mixed.
enum class CombinationConvention { AllThreeSigma, Paper };
// "3sigma", "paper": combination.convention's values and the result JSON's names.
inline constexpr json::EnumNames<CombinationConvention, 2> kCombinationConventionNames{{{
    {CombinationConvention::AllThreeSigma, "3sigma"},
    {CombinationConvention::Paper, "paper"},
}}};

// How the drift measured by HSFE's and LSFE's reference visits is treated.
struct DriftOptions {
    // Take it out of the LSFE's points (drift.remove_lsfe). HSFE's (drift.remove_hsfe) is off:
    // its per-route trend already takes out a drift that is slow against a route, and
    // the visits' noise would be added (docs/METHOD-NOTES.md, "Drift").
    bool remove_lsfe = true;
    bool remove_hsfe = false;
    double max_temperature_range_c = 1.0;       // drift.max_temperature_range_c: warn above, lab or sensor
    double max_residual_time_correlation = 0.2; // drift.max_residual_time_correlation: warn above (LSFE)
};

// What a part takes as the table's position at a step. Readback (the default): the mean of
// the turntable's readbacks recorded with the step's captures, so the table's real position
// and not the one it was told to go to; TE single removes, capture by capture, the table's
// motion that readback saw, and the static TE the table's motion from each attitude.
// Commanded: the plan's angles, as the method states them.
enum class TableReference { Readback, Commanded };

// "readback", "commanded": the options' and the result JSON's names.
inline constexpr json::EnumNames<TableReference, 2> kTableReferenceNames{{{
    {TableReference::Readback, "readback"},
    {TableReference::Commanded, "commanded"},
}}};
const char *tableReferenceName(TableReference reference);

// Which reference a part used, step by step: what was asked for, and where each step's
// position came from. A session older than schema version 3 has no readback per capture;
// there the step's settled readback (steps.readback_*) stands in, and a step with no
// readback at all falls back to the commanded angles.
struct ReferenceUse {
    TableReference option = TableReference::Readback;
    int capture_readback_steps = 0;  // the mean of the readbacks with the step's captures
    int settled_readback_steps = 0;  // the settled readback before the captures
    int commanded_steps = 0;         // the plan's angles (asked for, or no readback)
    // "readback (capture readback at 60 of 60 steps)", for tables and reports.
    std::string describe() const;
};

// The options of a session's analysis; each has a dotted name for `--set`
// (see analysis_options.h).
struct AnalysisOptions {
    TemporalErrorOptions te_single;        // te.confidence_level, te.equivalent_stars
    StaticTemporalErrorOptions te_static;  // te_static.polynomial_order, ...
    HsfeOptions hsfe;                      // hsfe.trend_order, hsfe.harmonics, ...
    LsfeOptions lsfe;                      // lsfe.surface_order, lsfe.estimate_camera, ...
    int combination_star_count = 9;        // formula 15 (the paper: 9 of 13-20 in the field)
    CombinationConvention combination_convention = CombinationConvention::AllThreeSigma;  // combination.convention
    StarLayout star_layout;                // behind the roll figure (combination.star_layout)
    DriftOptions drift;                    // drift.remove, ...
    SensitivityOptions sensitivity;        // sensitivity.detection_probability, sensitivity.psf_sigma_px, ...
    RateOptions rate;                      // rate.tracking_threshold, rate.confidence_level
    ThermalOptions thermal;                // thermal.confidence_level, thermal.same_temperature_c
    // A part with a smaller share of its planned steps done is incomplete (parts.min_valid_share).
    double min_valid_share = 0.9;
    // The table's position each part takes (te.reference, hsfe.reference, lsfe.reference).
    TableReference te_reference = TableReference::Readback;
    TableReference te_static_reference = TableReference::Readback;
    TableReference hsfe_reference = TableReference::Readback;
    TableReference lsfe_reference = TableReference::Readback;
    // TE single: the readbacks are smoothed by a centred moving mean over this many captures
    // (odd; 1, the default: each capture's own) before the table's motion is taken out. A
    // wider window adds less of a noisy readback's own white noise to the centroids, and
    // follows a fast wander less closely (te.readback_window).
    int te_readback_window = 1;
    // TE static: the same for the attitude samples' readbacks, over this many samples of a
    // step (odd; 1, the default, follows a fast wander: with 25 a 3" wander of 10 s
    // correlation left the static TE X 16 times the sensor's. A wider window suits a table
    // whose readback is noisy and whose motion is slow: on the paper bench, whose readback
    // draws its 0.02" of jitter independently of the attitudes, 25 gives static TE X
    // 0.1537" against 0.1623" with 1 and 0.1538" with the commanded angles)
    // (te_static.readback_window).
    int te_static_readback_window = 1;
};

// How much of one part's plan was done: planned steps, those done, and the share.
struct PartCompleteness {
    std::string part;     // "te-single", "hsfe", ...
    int planned = 0;
    int done = 0;
    double share() const { return planned > 0 ? static_cast<double>(done) / planned : 1.0; }
};

// A part of the result that could not be analysed, and why; its figures are absent and
// the other parts keep theirs. `part` is a plan part ("te-single", "te-static", "hsfe",
// "lsfe") or "combination".
struct PartFailure {
    std::string part;
    std::string reason;
};

// One te-single position, summarised for the scatter and sigma-map plots.
struct TePositionSummary {
    int step_index = 0;
    double expected_x_px = 0.0;
    double expected_y_px = 0.0;
    double mean_x_px = 0.0;
    double mean_y_px = 0.0;
    double sigma_x_px = 0.0;
    double sigma_y_px = 0.0;
    int samples = 0;
    int lost = 0;
};

// The drift of one part (HSFE or LSFE) as its reference visits measured it, and what the
// analysis did with it. Centroid figures are in pixels.
struct PartDrift {
    std::string part;                 // "hsfe" or "lsfe"
    int visits = 0;                   // reference visits done
    bool removed = false;             // taken out of the part's points (drift.remove_*, >= 2 visits)
    DriftAxisSummary x;               // the reference's centroid along detector X
    DriftAxisSummary y;
    // max - min of the readings during the part; NaN when the session has none then.
    double lab_temperature_range_c = std::numeric_limits<double>::quiet_NaN();
    double sensor_temperature_range_c = std::numeric_limits<double>::quiet_NaN();
    // LSFE: Pearson's correlation of the surface fit's residuals with the time of each point.
    std::optional<double> residual_time_correlation_x;
    std::optional<double> residual_time_correlation_y;
    std::vector<std::string> warnings;  // also in CampaignResult::notes
};

// A pass/fail check of one result against its specification limit. A limit is stated at
// 3 sigma and compared with the figure's 3-sigma value (a 1-sigma figure times 3); a limit
// on a mean (a bias) bounds its size. `value_arcsec` is the value compared, at `level`.
struct SpecificationCheck {
    std::string quantity;   // e.g. "te_single.x"
    std::string ecss_term;  // "temporal noise", "pixel spatial error", "FOV spatial error", "bias"
    double value_arcsec = 0.0;
    double limit_arcsec = 0.0;
    bool pass = false;
    SigmaLevel level = SigmaLevel::Three;
    // The limiting magnitude: a magnitude, not arcsec, and a limit the value must reach
    // (at least as faint), not one it must stay under.
    const char *unit = "arcsec";
    bool at_least = false;
};

// Everything the analysis of one session found: the parts its procedure ran, and the
// combination when TE, HSFE and LSFE are all there.
struct CampaignResult {
    std::string procedure;           // of the session
    double pixel_angle_arcsec = 0.0;
    AnalysisOptions options;

    std::optional<SingleStarTemporalError> te_single;
    std::vector<TePositionSummary> te_positions;
    // The table reference each part used (absent for a part not analysed).
    std::optional<ReferenceUse> te_reference;
    std::optional<ReferenceUse> te_static_reference;  // steps: attitude-series steps
    std::optional<ReferenceUse> hsfe_reference;
    std::optional<ReferenceUse> lsfe_reference;

    // x and y are the boresight's errors along the sensor's X and Y axes (rotations about
    // Y and X respectively), z the roll; `errors` keeps the rotations about X, Y, Z.
    std::optional<StaticTemporalError> te_static;
    int te_static_star_count = 0;    // median stars per attitude sample

    std::optional<HsfeResult> hsfe;
    std::optional<LsfeResult> lsfe;

    std::optional<ErrorBudget> budget;  // formula 14 + 15 + roll from geometry
    std::vector<PartDrift> drift;       // HSFE, LSFE: as analysed
    std::optional<SensitivityResult> sensitivity;  // beyond the method: detection and NEA against magnitude
    std::optional<RateResult> rate;                // beyond the method: error, noise and tracking against rate
    std::optional<ThermalResult> thermal;          // beyond the method: bias against the sensor's temperature

    std::vector<SpecificationCheck> checks;
    std::vector<std::string> notes;     // what the analysis could not use, and why
    std::vector<PartCompleteness> completeness;  // one per part of the plan, in plan order
    std::vector<PartFailure> not_analysed;       // in analysis order, the combination last
};

// The parts whose share of done steps is below options.min_valid_share.
std::vector<PartCompleteness> incompleteParts(const CampaignResult &result);

// Whether the result lacks something its plan asked for: a part with too few done steps,
// or a part (or the combination) that could not be analysed.
bool resultIsIncomplete(const CampaignResult &result);

// The unit's overall verdict, as a test executive gives it. Fail when any specification
// check fails, whatever else is missing; otherwise Incomplete when the result lacks
// something its plan asked for (a unit with a part missing has not passed); otherwise
// Pass when there were checks and all passed, and NoLimits when none was asked for.
enum class UnitVerdict { Pass, Fail, Incomplete, NoLimits };
UnitVerdict unitVerdictOf(const CampaignResult &result);
// "PASS", "FAIL", "INCOMPLETE", "NO VERDICT".
std::string unitVerdictName(UnitVerdict verdict);

} // namespace starbench
