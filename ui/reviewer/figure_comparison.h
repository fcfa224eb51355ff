#pragma once

#include "core/campaign/campaign_checks.h"

#include <QAbstractTableModel>
#include <QString>
#include <optional>
#include <vector>

namespace starbench::ui {

// One quantity of two results side by side (a re-analysis and the original, or two
// sessions): each value when that result has it, with its sigma level, and B - A and B / A
// when both have it at the same level (a 3-sigma combination is not compared with an older
// result's mixed one). The label is A's, or "A's → B's" when the two name the quantity
// differently.
struct FigureComparisonRow {
    std::string quantity;
    std::string label;
    std::string ecss_term;
    std::optional<double> a_arcsec;
    std::optional<double> b_arcsec;
    std::optional<double> difference_arcsec;  // b - a
    std::optional<double> ratio;              // b / a; empty when a is 0
    std::optional<bool> a_pass;               // the check of each side, when it has a limit
    std::optional<bool> b_pass;
    std::optional<SigmaLevel> a_level;
    std::optional<SigmaLevel> b_level;
};

// Every quantity of either result, in A's report order, then B's further ones.
std::vector<FigureComparisonRow> compareFigures(const std::vector<ResultFigure> &a, const std::vector<SpecificationCheck> &a_checks,
                                                const std::vector<ResultFigure> &b, const std::vector<SpecificationCheck> &b_checks);

// The rows whose two values differ by more than `tolerance_arcsec` (or are on one side
// only, or at different levels).
std::vector<std::string> differingQuantities(const std::vector<FigureComparisonRow> &rows, double tolerance_arcsec = 0.0);

// The comparison as a table: Quantity, ECSS term, A, B, B - A, B / A. Column titles
// for A and B are given (e.g. "original" / "re-analysis", or two serials).
class FigureComparisonModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Label, Term, A, B, Difference, Ratio, ColumnCount };
    static constexpr int kValueRole = Qt::UserRole;  // the number behind a value cell

    using QAbstractTableModel::QAbstractTableModel;

    void setComparison(std::vector<FigureComparisonRow> rows, const QString &a_title, const QString &b_title);
    const std::vector<FigureComparisonRow> &rows() const { return rows_; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<FigureComparisonRow> rows_;
    QString a_title_, b_title_;
};

} // namespace starbench::ui
