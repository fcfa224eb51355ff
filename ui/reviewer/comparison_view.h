#pragma once

#include "ui/reviewer/figure_comparison.h"

#include <QWidget>

class QLabel;
class QTableView;

namespace starbench::ui {

class IntegrityBanner;
class ReviewerController;

// Two sessions side by side (one unit before and after calibration, or two units):
// what each is, whether each can be trusted, and every figure of both with the
// difference and the ratio.
class ComparisonView : public QWidget {
    Q_OBJECT
public:
    explicit ComparisonView(ReviewerController &controller, QWidget *parent = nullptr);

    FigureComparisonModel &comparison() { return comparison_; }
    QString sideText(int side) const;  // 0: A, 1: B
    QString statusText() const;

private:
    void showComparison();

    ReviewerController &controller_;
    QLabel *side_[2];
    IntegrityBanner *banner_[2];
    QLabel *status_;
    QTableView *table_;
    FigureComparisonModel comparison_;
};

} // namespace starbench::ui
