#pragma once

#include "ui/reviewer/review_plots.h"

#include <QScrollArea>
#include <QStringList>
#include <vector>

class QVBoxLayout;
class QwtPlot;

namespace starbench::ui {

// Every plot of the open session, one under the other in a scroll area. A plot that
// cannot be built from the data shows why in its place.
class ReviewPlotsPanel : public QScrollArea {
    Q_OBJECT
public:
    explicit ReviewPlotsPanel(QWidget *parent = nullptr);
    void setSession(const std::shared_ptr<const ReviewedSession> &session);
    QStringList plotTitles() const { return titles_; }
    QStringList failedPlots() const { return failed_; }  // "title: why"
    std::vector<QwtPlot *> plots() const { return plots_; }

private:
    QWidget *content_;
    QVBoxLayout *layout_;
    QStringList titles_;
    QStringList failed_;
    std::vector<QwtPlot *> plots_;
};

} // namespace starbench::ui
