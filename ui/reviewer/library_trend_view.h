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
// Lives on the UI thread. showTrend() reads the files on the thread pool (each file opened
// read-only by the worker alone) and draws when the read comes back; a newer showTrend()
// supersedes a read still running, whose result is dropped.
class LibraryTrendView : public QWidget {
    Q_OBJECT
public:
    explicit LibraryTrendView(ReviewerController &controller, QWidget *parent = nullptr);

    void setQuery(const QString &quantity, const QString &uut_model);
    // Starts reading the library's sessions off the UI thread; the trend is drawn, or the
    // status says why there is none, when the read is done (then trendShown).
    void showTrend();
    // A read started by showTrend() has not come back yet.
    bool isReading() const { return reading_; }

    const std::optional<TrendChartData> &chartData() const { return chart_; }
    QString statusText() const;
    QwtPlot *plot() const { return plot_; }

signals:
    void trendShown();

private:
    ReviewerController &controller_;
    QLineEdit *quantity_;
    QLineEdit *model_;
    QComboBox *axis_;
    QLabel *status_;
    QwtPlot *plot_;
    std::optional<LibraryTrend> trend_;
    std::optional<TrendChartData> chart_;
    int generation_ = 0;   // of the latest showTrend()
    bool reading_ = false;
    void draw();
};

} // namespace starbench::ui
