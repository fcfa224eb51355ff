#pragma once

#include <QVector>
#include <qwt_plot_curve.h>
#include <vector>

namespace starbench::ui {

// When a live trace's samples stop for a while (the window's acquisition rests while a
// test wizard holds the bench, or the UI thread was busy), the curve must not draw a
// straight line across the time nobody measured. A gap is an interval longer than
// max(min_gap_s, median_factor x the median interval of the samples shown).
struct TraceGapRule {
    double min_gap_s = 1.0;
    double median_factor = 5.0;
};

// The index of the first sample of every unbroken piece of the trace, 0 first; empty for
// no samples. `time_s` is in the order the samples came (non-decreasing).
std::vector<int> traceSegmentStarts(const QVector<double> &time_s, const TraceGapRule &rule = {});

// A curve drawn as separate pieces, each joined only within itself.
class SegmentedCurve : public QwtPlotCurve {
public:
    using QwtPlotCurve::QwtPlotCurve;
    // The first sample of each piece (traceSegmentStarts); set with the samples.
    void setSegmentStarts(std::vector<int> starts) { starts_ = std::move(starts); }
    const std::vector<int> &segmentStarts() const { return starts_; }

    void drawSeries(QPainter *painter, const QwtScaleMap &x_map, const QwtScaleMap &y_map,
                    const QRectF &canvas_rect, int from, int to) const override;

private:
    std::vector<int> starts_;
};

} // namespace starbench::ui
