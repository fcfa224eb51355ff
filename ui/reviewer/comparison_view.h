#pragma once

#include "ui/reviewer/figure_comparison.h"

#include <QStringList>
#include <QWidget>
#include <vector>

class QLabel;
class QTabWidget;
class QTableView;
class QVBoxLayout;
class QwtPlot;

namespace starbench::ui {

class IntegrityBanner;
class ReviewerController;

// Two sessions side by side (one unit before and after calibration, or two units):
// what each is, whether each can be trusted, every figure of both with the difference and
// the ratio, and the plots both have with A's and B's curves on the same axes.
class ComparisonView : public QWidget {
    Q_OBJECT
public:
    explicit ComparisonView(ReviewerController &controller, QWidget *parent = nullptr);

    FigureComparisonModel &comparison() { return comparison_; }
    QString sideText(int side) const;  // 0: A, 1: B
    QString statusText() const;
    // The overlaid plots shown (one per title both sessions have) and their titles.
    const std::vector<QwtPlot *> &overlayPlots() const { return overlay_plots_; }
    QStringList overlayTitles() const { return overlay_titles_; }
    QTabWidget &pages() { return *pages_; }

private:
    void showComparison();
    void showOverlays();

    ReviewerController &controller_;
    QLabel *side_[2];
    IntegrityBanner *banner_[2];
    QLabel *status_;
    QTableView *table_;
    QTabWidget *pages_;
    QWidget *overlay_content_;
    QVBoxLayout *overlay_layout_;
    std::vector<QwtPlot *> overlay_plots_;
    QStringList overlay_titles_;
    FigureComparisonModel comparison_;
};

} // namespace starbench::ui
