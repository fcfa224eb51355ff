#pragma once

#include "../support/starbench_process.h"

#include <QString>
#include <QStringList>

// The real starbench, run as a child process, and the sessions the reviewer's tests
// review, recorded with it.
namespace reviewer_sessions {

using Outcome = starbench::testing_support::StarbenchOutcome;
using starbench::testing_support::runStarbench;

// The integer the first row of `sql` gives, read-only; -1 when the file or query fails.
int queryCount(const QString &path, const char *sql);

// Records into `folder`: a.starbench and c.starbench (te-single, unit SN-A, two seeds,
// passing te_single.x <= 50), b.starbench (te-static, unit SN-B, failing te_static.x),
// d.starbench (a small LSFE grid, SN-D, no limits), garbage.starbench (random bytes)
// and tampered.starbench (a copy of a with one capture changed behind its guards).
// Returns what went wrong, or an empty string.
QString recordReviewerSessions(const QString &folder);

} // namespace reviewer_sessions
