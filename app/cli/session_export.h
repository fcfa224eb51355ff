#pragma once

#include "core/session/session_store.h"

#include <QString>
#include <string>

namespace starbench::app {

// How an export is marked: empty for a verified session; otherwise why it is not, and
// every output says so (CSV: a first line "# unverified: <reason>"; the result JSON: a
// "verification" field "unverified: <reason>").
struct ExportMark {
    std::string unverified_reason;
};

// CSV exports of a session's raw data (header row, one record a row, '.' decimal point,
// full precision). Each returns the number of rows written; each file is written whole or
// not at all (files::AtomicFileWriter), and a failure throws files::FileWriteError
// naming the file and the system's reason.
// Captures carry their step's plan (part, route, route step, commanded table angles,
// expected pixel) and outcome (status, settled readback), and the table's readback with
// each capture (capture_readback_*, empty where the table reported none), so that every
// figure can be recomputed from this file alone; steps list every planned step, run or not.
long long exportCaptures(const Session &session, const QString &path, const ExportMark &mark = {});
long long exportSteps(const Session &session, const QString &path, const ExportMark &mark = {});
long long exportAttitudes(const Session &session, const QString &path, const ExportMark &mark = {});
long long exportEnvironment(const Session &session, const QString &path, const ExportMark &mark = {});
// The session's latest analysis result (schema starbench.result); throws when it has none.
void exportLatestResult(const Session &session, const QString &path, const ExportMark &mark = {});

} // namespace starbench::app
