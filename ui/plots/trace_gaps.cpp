#include "ui/plots/trace_gaps.h"

#include <algorithm>

namespace starbench::ui {

std::vector<int> traceSegmentStarts(const QVector<double> &time_s, const TraceGapRule &rule)
{
    if (time_s.isEmpty())
        return {};
    std::vector<int> starts{0};
    if (time_s.size() < 2)
        return starts;
    std::vector<double> intervals_s;
    intervals_s.reserve(static_cast<std::size_t>(time_s.size() - 1));
    for (qsizetype i = 1; i < time_s.size(); ++i)
        intervals_s.push_back(time_s[i] - time_s[i - 1]);
    std::vector<double> sorted = intervals_s;
    const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
    std::nth_element(sorted.begin(), middle, sorted.end());
    const double gap_s = std::max(rule.min_gap_s, rule.median_factor * *middle);
    for (std::size_t i = 0; i < intervals_s.size(); ++i)
        if (intervals_s[i] > gap_s)
            starts.push_back(static_cast<int>(i + 1));
    return starts;
}

void SegmentedCurve::drawSeries(QPainter *painter, const QwtScaleMap &x_map, const QwtScaleMap &y_map,
                                const QRectF &canvas_rect, int from, int to) const
{
    const int last = to < 0 ? static_cast<int>(dataSize()) - 1 : to;
    if (starts_.size() < 2) {
        QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, from, last);
        return;
    }
    for (std::size_t k = 0; k < starts_.size(); ++k) {
        const int begin = std::max(from, starts_[k]);
        const int end = std::min(last, k + 1 < starts_.size() ? starts_[k + 1] - 1 : last);
        if (begin <= end)
            QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, begin, end);
    }
}

} // namespace starbench::ui
