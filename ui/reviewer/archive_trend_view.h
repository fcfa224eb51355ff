#pragma once

#include "ui/plots/trend_plot.h"

#include <optional>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;
class QwtPlot;

namespace starbench::ui {

class ArchiveSource;

// The archive's trends in the window: a figure (e.g. lsfe.x) of every archived session
// against unit serial or date as a control chart (buildTrendPlot over core's trend and
// control limits), narrowed by model and procedure; and a unit's history, every session of a
// serial across its firmware versions. Asks the source and shows what comes back.
class ArchiveTrendView : public QWidget {
    Q_OBJECT
public:
    explicit ArchiveTrendView(ArchiveSource &source, QWidget *parent = nullptr);

    void showTrend();
    void showHistory();

    // What the plot shows now (none before a trend is read, or when it had no points).
    const std::optional<TrendChartData> &chartData() const { return chart_; }
    QwtPlot *plot() const { return plot_; }

private:
    void drawTrend();
    void fillHistory(const QString &serial);

    ArchiveSource &source_;
    QLineEdit *quantity_;
    QLineEdit *model_;
    QLineEdit *procedure_;
    QComboBox *axis_;
    QLabel *trend_status_;
    QwtPlot *plot_;
    QLineEdit *serial_;
    QLabel *history_status_;
    QTableWidget *history_;
    std::optional<TrendChartData> chart_;
    bool trend_read_ = false;
};

} // namespace starbench::ui
