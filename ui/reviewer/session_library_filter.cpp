#include "ui/reviewer/session_library_filter.h"

#include "ui/reviewer/session_library_model.h"

namespace starbench::ui {

bool LibraryFilterCriteria::isEmpty() const
{
    return search.trimmed().isEmpty() && uut_serial.trimmed().isEmpty() && procedure.isEmpty() && !from.isValid()
        && !to.isValid() && outcome == Outcome::Any;
}

SessionLibraryFilter::SessionLibraryFilter(QObject *parent) : QSortFilterProxyModel(parent)
{
    setSortRole(SessionLibraryModel::kSortRole);
}

bool SessionLibraryFilter::matches(const SessionSummary &s, const LibraryFilterCriteria &c)
{
    if (c.isEmpty())
        return true;
    if (s.integrity == SessionIntegrityState::Damaged)
        return c.search.trimmed().isEmpty() ? false : s.file_name.contains(c.search.trimmed(), Qt::CaseInsensitive);
    const QString search = c.search.trimmed();
    if (!search.isEmpty()) {
        const bool found = s.file_name.contains(search, Qt::CaseInsensitive) || s.uut_serial.contains(search, Qt::CaseInsensitive)
            || s.uut_model.contains(search, Qt::CaseInsensitive) || s.procedure.contains(search, Qt::CaseInsensitive)
            || s.operator_name.contains(search, Qt::CaseInsensitive);
        if (!found)
            return false;
    }
    const QString serial = c.uut_serial.trimmed();
    if (!serial.isEmpty() && !s.uut_serial.contains(serial, Qt::CaseInsensitive))
        return false;
    if (!c.procedure.isEmpty() && s.procedure != c.procedure)
        return false;
    if (c.from.isValid() || c.to.isValid()) {
        if (!s.created.isValid())
            return false;
        const QDate day = s.created.toUTC().date();
        if (c.from.isValid() && day < c.from)
            return false;
        if (c.to.isValid() && day > c.to)
            return false;
    }
    if (c.outcome == LibraryFilterCriteria::Outcome::Pass && s.verdict != SessionVerdict::Pass)
        return false;
    if (c.outcome == LibraryFilterCriteria::Outcome::Fail && s.verdict != SessionVerdict::Fail)
        return false;
    return true;
}

void SessionLibraryFilter::setCriteria(const LibraryFilterCriteria &criteria)
{
    criteria_ = criteria;
    invalidateFilter();
}

bool SessionLibraryFilter::filterAcceptsRow(int source_row, const QModelIndex &source_parent) const
{
    const auto *library = qobject_cast<const SessionLibraryModel *>(sourceModel());
    if (!library || source_parent.isValid())
        return true;
    return matches(library->summaryAt(source_row), criteria_);
}

} // namespace starbench::ui
