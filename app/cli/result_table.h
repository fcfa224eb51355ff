#pragma once

#include "core/campaign/campaign_checks.h"

#include <QString>
#include <QTextStream>
#include <map>
#include <string>

namespace starbench::app {

// The figures of the method's paper (METHOD.md), by quantity, for `--reference paper`.
const std::map<std::string, double> &paperFigures();

// Prints the figures as a table: quantity, 3 sigma (arcsec), interval, ECSS term, and
// the specification check and reference value where there are any; then a row for each
// part in `not_analysed` (NOT ANALYSED and the reason) in place of its figures.
void printResultTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const std::map<std::string, double> *reference, QTextStream &out,
                      const std::vector<PartFailure> &not_analysed = {});

// The result's table, notes and INCOMPLETE lines (a part with too few done steps, a part
// not analysed), as `run` and `analyze` print them.
void printResult(const CampaignResult &result, const std::map<std::string, double> *reference, QTextStream &out);

// The exit code a finished analysis ends with: kExitSpecFailed when a figure is beyond its
// limit, else kExitIncomplete when the result is incomplete (resultIsIncomplete), else kExitOk.
int resultExitCode(const CampaignResult &result);

} // namespace starbench::app
