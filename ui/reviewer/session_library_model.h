#pragma once

#include "ui/reviewer/session_summary.h"

#include <QAbstractTableModel>
#include <vector>

namespace starbench::ui {

// The sessions of a library folder, one row per .starbench file (damaged ones included,
// with their error). Lives on the UI thread; the scanner fills it.
class SessionLibraryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { File, Serial, Model, Procedure, Date, Operator, Result, Integrity, ColumnCount };
    // Qt::UserRole: the value to sort by (the date as a QDateTime, the rest as text).
    static constexpr int kSortRole = Qt::UserRole;
    static constexpr int kPathRole = Qt::UserRole + 1;

    using QAbstractTableModel::QAbstractTableModel;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    void clear();
    // Adds a row, or replaces the row of the same path (a rescanned or re-analysed file).
    void addOrReplace(const SessionSummary &summary);
    const SessionSummary &summaryAt(int row) const { return rows_.at(static_cast<std::size_t>(row)); }
    int rowOfPath(const QString &path) const;  // -1 when not listed

private:
    std::vector<SessionSummary> rows_;
};

} // namespace starbench::ui
