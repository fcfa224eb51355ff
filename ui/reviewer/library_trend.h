#pragma once

#include "core/archive/archive_read.h"

#include <QString>
#include <QStringList>
#include <string>

namespace starbench::ui {

// The trend of one figure (e.g. "te_single.x") across the session files of a folder, as the
// archive's trend reads it across archived sessions: each session's latest stored analysis,
// one point per session that has the figure, by creation time (then serial), with its interval and the
// limit its check used, and the control limits mean +- 3 sigma (archive::computeControlLimits).
struct LibraryTrend {
    archive::Trend trend;  // session_uuid holds the session's path
    int sessions_read = 0;        // the files of the unit model looked at
    QStringList skipped;          // "file: why" (unreadable, integrity failed, no analysis)
};

// Reads `paths` read-only. `uut_model` empty: every model. A session whose raw data failed
// its integrity check is skipped, never plotted. Never throws for a bad file (it is
// skipped); throws std::invalid_argument for an empty quantity.
LibraryTrend libraryTrend(const QStringList &paths, const std::string &quantity, const QString &uut_model);

} // namespace starbench::ui
