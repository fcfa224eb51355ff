#pragma once

#include "app/cli/options.h"
#include "core/measure/single_star_te_run.h"

#include <QJsonObject>
#include <QTextStream>

namespace starbench::app {

// The result of a headless run as a self-describing JSON document: what was run on
// which bench, every centroid, and the result.
QJsonObject resultToJson(const Options &options, const std::string &bench_description,
                         const SingleStarTeRunConfig &config, const SingleStarTeRunResult &result);

// Runs the single-star temporal-error measurement on the chosen bench, prints progress
// and a result table to `out`, and writes the JSON result. Returns the exit code:
// 0 done, 1 the measurement or the file failed, 2 the bench could not be built from
// the options (the message says why).
int runHeadless(const Options &options, QTextStream &out, QTextStream &err);

} // namespace starbench::app
