#pragma once

#include "ui/reviewer/figure_comparison.h"

#include <QWidget>
#include <string>
#include <utility>
#include <vector>

class QLabel;
class QPushButton;
class QTableView;
class QTableWidget;

namespace starbench::ui {

class ReviewerController;

// Re-analysis of the open session: the analysis options by name (editable values), a
// button to analyse again, the original and the new figures side by side with their
// differences, and "Save as new result". The work is the controller's.
class ReanalysisPanel : public QWidget {
    Q_OBJECT
public:
    explicit ReanalysisPanel(ReviewerController &controller, QWidget *parent = nullptr);

    // Shows the options of the open session's analysis.
    void resetOptions();
    // Sets one option's value in the table (as the user would); false for an unknown name.
    bool setOption(const QString &name, const QString &value);
    std::vector<std::pair<std::string, std::string>> options() const;
    FigureComparisonModel &comparison() { return comparison_; }
    QString statusText() const;

    void startReanalysis();
    void saveResult();

private:
    void showComparison();

    ReviewerController &controller_;
    QTableWidget *options_;
    QTableView *table_;
    FigureComparisonModel comparison_;
    QPushButton *analyse_;
    QPushButton *save_;
    QLabel *status_;
};

} // namespace starbench::ui
