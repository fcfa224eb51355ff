#pragma once

#include "ui/wizard/provisional_analysis.h"

#include <QStringList>
#include <QWidget>
#include <map>

class QLabel;
class QTabWidget;
class QwtPlot;

namespace starbench::ui {

class LivePlotView;

// The analysis plots of a run, one tab each, as the data allows: TE sigma per position,
// centroid scatter and sigma map; the static TE's attitude error series; the HSFE
// residuals along each route and the S-curves; the LSFE error vectors and residual map
// (and, for a final result, the fitted surface); the sensitivity's detection and NEA against
// magnitude. showSnapshot() rebuilds them in place, keeping
// an operator's zoom; every plot zooms, pans and exports (LivePlotView).
class AnalysisPlotsView : public QWidget {
    Q_OBJECT
public:
    explicit AnalysisPlotsView(QWidget *parent = nullptr);

    // A provisional snapshot is captioned "so far, N of M steps"; a final one is not.
    void showSnapshot(const AnalysisSnapshot &snapshot);
    // Keys of the plots shown ("te-sigma", "te-scatter", "te-map", "attitude",
    // "hsfe-residual", "hsfe-scurve-x", "hsfe-scurve-y", "lsfe-vectors", "lsfe-residual",
    // "lsfe-surface", "sensitivity-detection", "sensitivity-nea", "rate-error", "rate-noise",
    // "rate-tracking", "thermal-bias-x", "thermal-bias-y"), in tab order.
    QStringList plotKeys() const;
    QwtPlot *plot(const QString &key) const;
    QString caption() const;
    // Wall time of the last showSnapshot(): the plots' rebuild on the UI thread.
    double lastRebuildMs() const { return last_rebuild_ms_; }

private:
    struct Shown {
        QwtPlot *plot = nullptr;
        LivePlotView *zoom = nullptr;
    };

    QLabel *caption_;
    QLabel *problems_;
    QTabWidget *tabs_;
    std::map<QString, Shown> shown_;
    double last_rebuild_ms_ = 0.0;
};

} // namespace starbench::ui
