#pragma once

#include "core/campaign/campaign_checks.h"

#include <QString>
#include <QTextStream>
#include <map>
#include <string>

namespace starbench::app {

// A figure of a reference, at the level it was stated at.
struct ReferenceFigure {
    double value_arcsec = 0.0;
    SigmaLevel level = SigmaLevel::Three;
};
using ReferenceFigures = std::map<std::string, ReferenceFigure>;

// The figures of the method's paper (METHOD.md), by quantity, for `--reference paper`: TE
// and HSFE at 3 sigma, LSFE at 1 sigma (formula 12), the combination at its mixed level.
const ReferenceFigures &paperFigures();

// The analysis options `--reference paper` implies: the paper's combination convention,
// unless `convention_set` says the user chose one (which then stands; a combined figure at
// another level shows no paper value).
void applyReferenceConvention(AnalysisOptions &options, bool reference_paper, bool convention_set);

// Prints the figures as a table: label, value, its sigma level, its unit (arcsec, ms,
// deg/s, mag, arcsec/degC), interval, ECSS term, and the specification check (at its
// level) and the reference value where there are any — a reference only beside a figure
// at the reference's level; then a row for each part in `not_analysed` (NOT ANALYSED and
// the reason) in place of its figures, and a "model:" line saying what each model-based
// figure assumed. The label column is as wide as the longest label.
void printResultTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const ReferenceFigures *reference, QTextStream &out,
                      const std::vector<PartFailure> &not_analysed = {});

// The sensitivity ladder rung by rung: detections, probability and its Wilson interval, the
// NEA beside its Cramer-Rao bound; then the limiting magnitude.
void printSensitivityTable(const SensitivityResult &sensitivity, QTextStream &out);

// The rate sweeps rate by rate and axis: samples tracked, the mean error and the lag along
// the motion, the 3 sigma noise; then the lag as a time offset and where tracking is lost.
void printRateTable(const RateResult &rate, QTextStream &out);
// The thermal profile plateau by plateau (setpoint, the sensor's temperature, leg, mean
// bias), then per axis the coefficient with its interval, the quadratic fit and the
// hysteresis with its interval.
void printThermalTable(const ThermalResult &thermal, QTextStream &out);

// The combination's convention line, the result's table, notes and INCOMPLETE lines (a
// part with too few done steps, a part not analysed), as `run` and `analyze` print them.
void printResult(const CampaignResult &result, const ReferenceFigures *reference, QTextStream &out);

// The exit code a finished analysis ends with: kExitSpecFailed when a figure is beyond its
// limit, else kExitIncomplete when the result is incomplete (resultIsIncomplete), else kExitOk.
int resultExitCode(const CampaignResult &result);

} // namespace starbench::app
