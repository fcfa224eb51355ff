#pragma once

#include "ui/plots/centroid_stats.h"

#include <QTimer>
#include <QVector>
#include <qwt_plot.h>

class QToolButton;

namespace starbench::ui {

class LivePlotView;
class SegmentedCurve;

// The live centroid trace: x and y of the spot, each relative to its first value since
// the star last moved by more than a pixel, in pixels, against the bench clock. Points
// may come faster than the screen needs (a run on the virtual clock commits thousands a
// second): the curves are redrawn at most every 50 ms, so the UI never waits on them.
// Where the samples stopped for a while (trace_gaps.h) the curves break instead of joining
// across the gap. The axes autoscale; zoom, pan, coordinate readout and export come from LivePlotView, and
// a zoom or pan holds until the user resets it. Under the plot, the RMS of x, y and their
// total over the points shown (centroid_stats.h), in pixels or, with the "arcsec" toggle
// and a pixel scale, in arcseconds (axis, curves and RMS alike), as PHD2's graph shows both.
class CentroidPlot : public QwtPlot {
    Q_OBJECT
public:
    explicit CentroidPlot(QWidget *parent = nullptr);
    void addCentroid(double time_s, double x_px, double y_px);
    // Forgets every sample (the next unit's run starts a new trace).
    void clear();
    int sampleCount() const { return static_cast<int>(time_s_.size()); }
    // The points the curves show (they catch up with sampleCount() at the next redraw).
    int shownCount() const;
    // The unbroken pieces the curves show (one while the samples came without a gap).
    int shownSegmentCount() const;
    LivePlotView &view() { return *view_; }

    // The sensor's pixel angle; 0 (the default) leaves the plot in pixels only.
    void setPixelScaleArcsec(double arcsec_per_px);
    void setShowArcsec(bool arcsec);
    bool showsArcsec() const { return show_arcsec_; }
    // Of the points shown, in the unit shown.
    CentroidRms rms() const;
    QString rmsText() const;

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void redraw();
    double unitPerPx() const { return show_arcsec_ ? arcsec_per_px_ : 1.0; }

    SegmentedCurve *x_curve_;
    SegmentedCurve *y_curve_;
    LivePlotView *view_;
    QVector<double> time_s_, dx_px_, dy_px_;
    double ref_x_px_ = 0.0;
    double ref_y_px_ = 0.0;
    QTimer redraw_timer_;
    double arcsec_per_px_ = 0.0;
    bool show_arcsec_ = false;
    QToolButton *unit_toggle_;
};

} // namespace starbench::ui
