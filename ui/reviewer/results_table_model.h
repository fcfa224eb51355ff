#pragma once

#include "core/campaign/campaign_checks.h"

#include <QAbstractTableModel>
#include <vector>

namespace starbench::ui {

// The figures of one analysis as a table: quantity, ECSS term, value at its sigma level
// with its confidence interval, the limit (and the 3-sigma value it was compared with) and
// pass/fail. A session that failed its integrity check keeps its
// figures visible but marked, so nobody reads them as a trustworthy result.
class ResultsTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Label, Quantity, Term, Value, Level, Interval, Limit, Verdict, ColumnCount };
    static constexpr int kValueRole = Qt::UserRole;  // Value column: the figure as a double

    using QAbstractTableModel::QAbstractTableModel;

    void setResult(std::vector<ResultFigure> figures, std::vector<SpecificationCheck> checks, bool trustworthy);
    const std::vector<ResultFigure> &figures() const { return figures_; }
    // The row of a quantity ("te_single.x"), or -1.
    int rowOf(const std::string &quantity) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<ResultFigure> figures_;
    std::vector<SpecificationCheck> checks_;
    bool trustworthy_ = true;
};

} // namespace starbench::ui
