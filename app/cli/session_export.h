#pragma once

#include "core/session/session_store.h"

#include <QString>

namespace starbench::app {

// CSV exports of a session's raw data (header row, one record a row, '.' decimal point,
// full precision). Each returns the number of rows written; throws std::runtime_error
// naming the file when it cannot be written (the file is written atomically).
long long exportCaptures(const Session &session, const QString &path);
long long exportAttitudes(const Session &session, const QString &path);
long long exportEnvironment(const Session &session, const QString &path);
// The session's latest analysis result (schema starbench.result); throws when it has none.
void exportLatestResult(const Session &session, const QString &path);

} // namespace starbench::app
