#pragma once

#include "ui/reviewer/session_summary.h"

#include <QDate>
#include <QSortFilterProxyModel>
#include <QString>

namespace starbench::ui {

// What the library shows. Empty text and invalid dates do not filter.
struct LibraryFilterCriteria {
    enum class Outcome { Any, Pass, Fail };

    QString search;      // in file name, serial, model, procedure, operator (case-insensitive)
    QString uut_serial;  // a part of the serial (case-insensitive)
    QString procedure;   // exactly, e.g. "te-single"
    QDate from;          // created on or after (UTC date)
    QDate to;            // created on or before
    Outcome outcome = Outcome::Any;

    bool isEmpty() const;
};

// The library's filter. The decision is `matches`, a plain function the tests call
// directly; a damaged file matches only while no criterion is set.
class SessionLibraryFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit SessionLibraryFilter(QObject *parent = nullptr);

    static bool matches(const SessionSummary &summary, const LibraryFilterCriteria &criteria);

    void setCriteria(const LibraryFilterCriteria &criteria);
    const LibraryFilterCriteria &criteria() const { return criteria_; }

protected:
    bool filterAcceptsRow(int source_row, const QModelIndex &source_parent) const override;

private:
    LibraryFilterCriteria criteria_;
};

} // namespace starbench::ui
