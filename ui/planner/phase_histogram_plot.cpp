#include "ui/planner/phase_histogram_plot.h"

#include "ui/plots/plot_interaction.h"

#include <QPen>
#include <qwt_legend.h>
#include <qwt_plot_histogram.h>
#include <qwt_samples.h>

namespace starbench::ui {
namespace {
// Bin i is centred on i / bins; x and y share the bin, side by side.
QVector<QwtIntervalSample> samplesOf(const std::vector<int> &counts, int bins, double offset)
{
    QVector<QwtIntervalSample> samples;
    const double width = 1.0 / bins;
    for (int i = 0; i < bins; ++i) {
        const double left = (i - 0.5) * width + offset * width;
        samples.push_back(QwtIntervalSample(counts[static_cast<std::size_t>(i)], left, left + 0.5 * width));
    }
    return samples;
}
} // namespace

PhaseHistogramPlot::PhaseHistogramPlot(QWidget *parent) : QwtPlot(parent)
{
    setTitle(tr("Sub-pixel phase of the planned positions"));
    setAxisTitle(QwtAxis::XBottom, tr("phase (px)"));
    setAxisTitle(QwtAxis::YLeft, tr("positions"));
    insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
    x_ = new QwtPlotHistogram(tr("x phase"));
    x_->setBrush(QColor(200, 60, 40, 180));
    x_->setPen(QPen(Qt::NoPen));
    x_->attach(this);
    y_ = new QwtPlotHistogram(tr("y phase"));
    y_->setBrush(QColor(40, 90, 200, 180));
    y_->setPen(QPen(Qt::NoPen));
    y_->attach(this);
    setMinimumHeight(180);
    view_ = new LivePlotView(*this);
}

void PhaseHistogramPlot::showHistogram(const PhaseHistogram &histogram)
{
    histogram_ = histogram;
    if (histogram.bins > 0) {
        x_->setSamples(samplesOf(histogram.x_counts, histogram.bins, 0.0));
        y_->setSamples(samplesOf(histogram.y_counts, histogram.bins, 0.5));
        setAxisScale(QwtAxis::XBottom, -0.5 / histogram.bins, 1.0 - 0.5 / histogram.bins);
    } else {
        x_->setSamples(QVector<QwtIntervalSample>());
        y_->setSamples(QVector<QwtIntervalSample>());
    }
    view_->update();  // keeps an operator's zoom over a new plan
}

} // namespace starbench::ui
