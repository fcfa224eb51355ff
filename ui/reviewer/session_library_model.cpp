#include "ui/reviewer/session_library_model.h"

#include <QBrush>
#include <QColor>

namespace starbench::ui {

int SessionLibraryModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SessionLibraryModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SessionLibraryModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const SessionSummary &s = summaryAt(index.row());
    if (role == kPathRole)
        return s.path;
    const bool damaged = s.integrity == SessionIntegrityState::Damaged;
    if (role == Qt::DisplayRole || role == kSortRole) {
        switch (index.column()) {
        case File:
            return s.file_name;
        case Serial:
            return s.uut_serial;
        case Model:
            return s.uut_model;
        case Procedure:
            return damaged ? tr("not a readable session") : s.procedure;
        case Date:
            if (role == kSortRole)
                return s.created;
            return s.created.isValid() ? s.created.toString(QStringLiteral("yyyy-MM-dd HH:mm")) : s.created_utc;
        case Operator:
            return s.operator_name;
        case Result:
            return verdictName(s.verdict);
        case Integrity:
            return integrityStateName(s.integrity);
        default:
            return {};
        }
    }
    if (role == Qt::ToolTipRole)
        return s.problem.isEmpty() ? s.path : s.path + QStringLiteral("\n") + s.problem;
    if (role == Qt::ForegroundRole) {
        if (index.column() == Integrity && s.integrity != SessionIntegrityState::Verified)
            return QBrush(s.integrity == SessionIntegrityState::Open ? QColor(0xb0, 0x70, 0x00) : QColor(0xc0, 0x00, 0x00));
        if (index.column() == Result && s.verdict == SessionVerdict::Fail)
            return QBrush(QColor(0xc0, 0x00, 0x00));
        if (index.column() == Result && s.verdict == SessionVerdict::Pass)
            return QBrush(QColor(0x00, 0x80, 0x00));
    }
    return {};
}

QVariant SessionLibraryModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case File:
        return tr("File");
    case Serial:
        return tr("Unit serial");
    case Model:
        return tr("Model");
    case Procedure:
        return tr("Procedure");
    case Date:
        return tr("Date (UTC)");
    case Operator:
        return tr("Operator");
    case Result:
        return tr("Result");
    case Integrity:
        return tr("Integrity");
    default:
        return {};
    }
}

void SessionLibraryModel::clear()
{
    beginResetModel();
    rows_.clear();
    endResetModel();
}

void SessionLibraryModel::addOrReplace(const SessionSummary &summary)
{
    const int row = rowOfPath(summary.path);
    if (row >= 0) {
        rows_[static_cast<std::size_t>(row)] = summary;
        emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
        return;
    }
    const int at = rowCount();
    beginInsertRows({}, at, at);
    rows_.push_back(summary);
    endInsertRows();
}

int SessionLibraryModel::rowOfPath(const QString &path) const
{
    for (std::size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].path == path)
            return static_cast<int>(i);
    return -1;
}

} // namespace starbench::ui
