#include "ui/reviewer/figure_comparison.h"

#include "ui/report/report_format.h"

#include <QBrush>
#include <QColor>
#include <cmath>

namespace starbench::ui {
namespace {

std::optional<bool> passOf(const std::vector<SpecificationCheck> &checks, const std::string &quantity)
{
    if (const SpecificationCheck *check = findCheck(checks, quantity))
        return check->pass;
    return std::nullopt;
}

QString valueText(const std::optional<double> &value_arcsec, const std::optional<SigmaLevel> &level,
                  const std::optional<bool> &pass)
{
    if (!value_arcsec)
        return QStringLiteral("—");
    QString text = formatArcsec(*value_arcsec);
    if (level)
        text += QLatin1Char(' ') + sigmaLevelText(*level);
    if (pass)
        text += *pass ? QStringLiteral("  PASS") : QStringLiteral("  FAIL");
    return text;
}

} // namespace

std::vector<FigureComparisonRow> compareFigures(const std::vector<ResultFigure> &a, const std::vector<SpecificationCheck> &a_checks,
                                                const std::vector<ResultFigure> &b, const std::vector<SpecificationCheck> &b_checks)
{
    std::vector<FigureComparisonRow> rows;
    auto rowOf = [&rows](const ResultFigure &f) -> FigureComparisonRow & {
        for (FigureComparisonRow &r : rows)
            if (r.quantity == f.quantity)
                return r;
        rows.push_back({f.quantity, f.label, f.ecss_term, {}, {}, {}, {}, {}, {}, {}, {}});
        return rows.back();
    };
    for (const ResultFigure &f : a) {
        FigureComparisonRow &row = rowOf(f);
        row.a_arcsec = f.value_arcsec;
        row.a_level = f.level;
        row.a_pass = passOf(a_checks, f.quantity);
    }
    for (const ResultFigure &f : b) {
        FigureComparisonRow &row = rowOf(f);
        // One quantity under another name on each side (an equivalent TE of 13 stars against
        // one of 9 after a re-analysis): the row names both, not only the first.
        if (row.label != f.label)
            row.label += " → " + f.label;
        row.b_arcsec = f.value_arcsec;
        row.b_level = f.level;
        row.b_pass = passOf(b_checks, f.quantity);
    }
    for (FigureComparisonRow &row : rows) {
        if (!row.a_arcsec || !row.b_arcsec || row.a_level != row.b_level)
            continue;
        row.difference_arcsec = *row.b_arcsec - *row.a_arcsec;
        if (*row.a_arcsec != 0.0)
            row.ratio = *row.b_arcsec / *row.a_arcsec;
    }
    return rows;
}

std::vector<std::string> differingQuantities(const std::vector<FigureComparisonRow> &rows, double tolerance_arcsec)
{
    std::vector<std::string> quantities;
    for (const FigureComparisonRow &row : rows)
        if (!row.difference_arcsec || std::abs(*row.difference_arcsec) > tolerance_arcsec)
            quantities.push_back(row.quantity);
    return quantities;
}

void FigureComparisonModel::setComparison(std::vector<FigureComparisonRow> rows, const QString &a_title, const QString &b_title)
{
    beginResetModel();
    rows_ = std::move(rows);
    a_title_ = a_title;
    b_title_ = b_title;
    endResetModel();
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
}

int FigureComparisonModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int FigureComparisonModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant FigureComparisonModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const FigureComparisonRow &r = rows_[static_cast<std::size_t>(index.row())];
    const auto number = [](const std::optional<double> &v) { return v ? QVariant(*v) : QVariant(); };
    if (role == kValueRole) {
        switch (index.column()) {
        case A:
            return number(r.a_arcsec);
        case B:
            return number(r.b_arcsec);
        case Difference:
            return number(r.difference_arcsec);
        case Ratio:
            return number(r.ratio);
        default:
            return QString::fromStdString(r.quantity);
        }
    }
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Label:
            return QString::fromStdString(r.label);
        case Term:
            return QString::fromStdString(r.ecss_term);
        case A:
            return valueText(r.a_arcsec, r.a_level, r.a_pass);
        case B:
            return valueText(r.b_arcsec, r.b_level, r.b_pass);
        case Difference:
            return r.difference_arcsec ? formatArcsec(*r.difference_arcsec) : QStringLiteral("—");
        case Ratio:
            return r.ratio ? formatNumber(*r.ratio, 3) : QStringLiteral("—");
        default:
            return {};
        }
    }
    if (role == Qt::ToolTipRole && index.column() == Label)
        return QString::fromStdString(r.quantity);
    if (role == Qt::ForegroundRole) {
        const std::optional<bool> &pass = index.column() == A ? r.a_pass : (index.column() == B ? r.b_pass : std::nullopt);
        if (pass)
            return QBrush(*pass ? QColor(0x00, 0x80, 0x00) : QColor(0xc0, 0x00, 0x00));
        if (index.column() == Difference && r.difference_arcsec && *r.difference_arcsec != 0.0)
            return QBrush(QColor(0x20, 0x40, 0xa0));
    }
    return {};
}

QVariant FigureComparisonModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Label:
        return tr("Quantity");
    case Term:
        return tr("ECSS term");
    case A:
        return tr("%1 (arcsec)").arg(a_title_);
    case B:
        return tr("%1 (arcsec)").arg(b_title_);
    case Difference:
        return tr("Difference (arcsec)");
    case Ratio:
        return tr("Ratio");
    default:
        return {};
    }
}

} // namespace starbench::ui
