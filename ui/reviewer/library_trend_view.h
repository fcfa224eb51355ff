#pragma once

#include "ui/plots/trend_plot.h"
#include "ui/reviewer/library_trend.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QwtPlot;

namespace starbench::ui {

class ReviewerController;

// One figure across the sessions of the reviewer's folder (libraryTrend over the library's
// files), narrowed to a unit model, as a control chart against unit serial or date
// (buildTrendPlot): the units of a day side by side without an archive.
class LibraryTrendView : public QWidget {
    Q_OBJECT
public:
    explicit LibraryTrendView(ReviewerController &controller, QWidget *parent = nullptr);

    void setQuery(const QString &quantity, const QString &uut_model);
    // Reads the library's sessions and draws the trend, or says why there is none.
    void showTrend();

    const std::optional<TrendChartData> &chartData() const { return chart_; }
    QString statusText() const;
    QwtPlot *plot() const { return plot_; }

private:
    ReviewerController &controller_;
    QLineEdit *quantity_;
    QLineEdit *model_;
    QComboBox *axis_;
    QLabel *status_;
    QwtPlot *plot_;
    std::optional<LibraryTrend> trend_;
    std::optional<TrendChartData> chart_;
    void draw();
};

} // namespace starbench::ui
