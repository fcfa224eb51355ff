#pragma once

#include "core/archive/archive_read.h"

#include <optional>
#include <QString>

namespace starbench::ui {

// What a reviewer typed into the archive's search: every field optional (empty: any).
struct ArchiveSearchFields {
    QString serial, model, procedure, operator_name, bench_role;
    QString from_date, to_date;  // YYYY-MM-DD, both days included
    std::optional<bool> passed;  // the latest analysis's checks: all pass / any fails
};

struct ArchiveSearch {
    archive::SessionFilter filter;
    QString error;  // empty, or which field is not right and why (nothing is searched then)
};

// The archive's filter of a search (the SQL is core/archive's listSessions). The dates are
// the sessions' creation days in UTC: `to_date` is included, so the filter ends before the
// next day.
ArchiveSearch archiveSearchOf(const ArchiveSearchFields &fields);

} // namespace starbench::ui
