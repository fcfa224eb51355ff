#include "ui/reviewer/results_table_model.h"

#include "ui/report/report_format.h"

#include <QBrush>
#include <QColor>

namespace starbench::ui {

void ResultsTableModel::setResult(std::vector<ResultFigure> figures, std::vector<SpecificationCheck> checks, bool trustworthy)
{
    beginResetModel();
    figures_ = std::move(figures);
    checks_ = std::move(checks);
    trustworthy_ = trustworthy;
    endResetModel();
}

int ResultsTableModel::rowOf(const std::string &quantity) const
{
    for (std::size_t i = 0; i < figures_.size(); ++i)
        if (figures_[i].quantity == quantity)
            return static_cast<int>(i);
    return -1;
}

int ResultsTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(figures_.size());
}

int ResultsTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ResultsTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const ResultFigure &f = figures_[static_cast<std::size_t>(index.row())];
    const SpecificationCheck *check = findCheck(checks_, f.quantity);
    if (role == kValueRole && index.column() == Value)
        return f.value_arcsec;
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Label:
            return QString::fromStdString(f.label);
        case Quantity:
            return QString::fromStdString(f.quantity);
        case Term:
            return QString::fromStdString(f.ecss_term);
        case Value:
            return trustworthy_ ? formatArcsec(f.value_arcsec) : tr("%1 (unverified)").arg(formatArcsec(f.value_arcsec));
        case Level:
            return sigmaLevelText(f.level);
        case Interval:
            return f.has_interval ? formatInterval(f.interval_arcsec) : QStringLiteral("—");
        case Limit:
            if (!check)
                return QStringLiteral("—");
            if (check->level == f.level)
                return formatArcsec(check->limit_arcsec);
            return tr("%1 (against the %2 value %3)")
                .arg(formatArcsec(check->limit_arcsec), sigmaLevelText(check->level), formatArcsec(check->value_arcsec));
        case Verdict:
            if (!check)
                return tr("no limit");
            return trustworthy_ ? checkVerdict(*check) : tr("%1 (unverified)").arg(checkVerdict(*check));
        default:
            return {};
        }
    }
    if (role == Qt::ToolTipRole && index.column() == Label && f.model_based)
        return tr("Not measured: %1").arg(QString::fromStdString(f.model));
    if (role == Qt::ForegroundRole) {
        if (!trustworthy_ && (index.column() == Value || index.column() == Verdict))
            return QBrush(QColor(0xc0, 0x00, 0x00));
        if (index.column() == Verdict && check)
            return QBrush(check->pass ? QColor(0x00, 0x80, 0x00) : QColor(0xc0, 0x00, 0x00));
    }
    return {};
}

QVariant ResultsTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Label:
        return tr("Figure");
    case Quantity:
        return tr("Quantity");
    case Term:
        return tr("ECSS term");
    case Value:
        return tr("Value (arcsec)");
    case Level:
        return tr("Level");
    case Interval:
        return tr("Confidence interval (arcsec)");
    case Limit:
        return tr("Limit (arcsec)");
    case Verdict:
        return tr("Result");
    default:
        return {};
    }
}

} // namespace starbench::ui
