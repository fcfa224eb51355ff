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
// the specification check and reference value where there are any.
void printResultTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const std::map<std::string, double> *reference, QTextStream &out);

} // namespace starbench::app
