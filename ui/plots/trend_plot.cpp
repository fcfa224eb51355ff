#include "ui/plots/trend_plot.h"

#include "ui/plots/plot_style.h"

#include <QDateTime>
#include <QPen>
#include <algorithm>
#include <cmath>
#include <qwt_date.h>
#include <qwt_date_scale_draw.h>
#include <qwt_date_scale_engine.h>
#include <qwt_interval_symbol.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

// The serial axis: a point's index labelled with its unit's serial.
class SerialScaleDraw : public QwtScaleDraw {
public:
    explicit SerialScaleDraw(QStringList labels) : labels_(std::move(labels)) {}
    QwtText label(double value) const override
    {
        const double index = std::round(value);
        if (std::abs(value - index) > 1e-6 || index < 0 || index >= static_cast<double>(labels_.size()))
            return {};
        return QwtText(labels_[static_cast<qsizetype>(index)]);
    }

private:
    QStringList labels_;
};

QVector<double> pick(const QVector<double> &values, const QVector<int> &indices)
{
    QVector<double> out;
    for (int i : indices)
        out.push_back(values[i]);
    return out;
}

// The mean is labelled on the left, the control limits on the right, above and below their
// lines, so that labels of close levels do not overlap.
void addLevel(QwtPlot &plot, double value, const QString &label, const QColor &colour, Qt::PenStyle style,
              Qt::Alignment alignment)
{
    auto *marker = new QwtPlotMarker(label);
    marker->setLineStyle(QwtPlotMarker::HLine);
    marker->setLinePen(colour, 1.0, style);
    marker->setYValue(value);
    QwtText text(label);
    text.setColor(colour);
    marker->setLabel(text);
    marker->setLabelAlignment(alignment);
    marker->attach(&plot);
}

} // namespace

TrendChartData trendChartData(const archive::Trend &trend, TrendAxis axis)
{
    if (trend.points.empty())
        throw std::invalid_argument("trend of " + trend.quantity + ": no archived session has this figure");
    TrendChartData d;
    d.quantity = QString::fromStdString(trend.quantity);
    d.axis = axis;
    for (std::size_t i = 0; i < trend.points.size(); ++i) {
        const archive::TrendPoint &p = trend.points[i];
        const int at = static_cast<int>(i);
        if (axis == TrendAxis::Date) {
            const QDateTime created = QDateTime::fromString(QString::fromStdString(p.created_utc), Qt::ISODate);
            if (!created.isValid())
                throw std::invalid_argument("trend of " + trend.quantity + ": session " + p.session_uuid +
                                            " has the creation time \"" + p.created_utc + "\", not ISO 8601");
            d.x.push_back(QwtDate::toDouble(created.toUTC()));
        } else {
            d.x.push_back(static_cast<double>(i));
        }
        d.labels.push_back(QString::fromStdString(p.serial));
        d.value_arcsec.push_back(p.value_arcsec);
        if (p.lower_arcsec && p.upper_arcsec) {
            d.with_interval.push_back(at);
            d.lower_arcsec.push_back(*p.lower_arcsec);
            d.upper_arcsec.push_back(*p.upper_arcsec);
        }
        if (p.limit_arcsec) {
            d.with_limit.push_back(at);
            d.limit_arcsec.push_back(*p.limit_arcsec);
        }
        if (p.out_of_control)
            d.out_of_control.push_back(at);
    }
    d.mean_arcsec = trend.mean_arcsec;
    d.sigma_arcsec = trend.sigma_arcsec;
    d.lower_control_arcsec = trend.lower_control_arcsec;
    d.upper_control_arcsec = trend.upper_control_arcsec;
    return d;
}

void buildTrendPlot(QwtPlot &plot, const TrendChartData &d)
{
    if (d.x.isEmpty())
        throw std::invalid_argument("trend plot: no points");
    const bool by_date = d.axis == TrendAxis::Date;
    resetPlot(plot, QStringLiteral("%1 across %2").arg(d.quantity, d.sessions_name),
              by_date ? QStringLiteral("session created (UTC)") : QStringLiteral("unit serial"),
              QStringLiteral("%1 (arcsec)").arg(d.quantity));
    if (by_date) {
        plot.setAxisScaleDraw(QwtAxis::XBottom, new QwtDateScaleDraw(Qt::UTC));
        plot.setAxisScaleEngine(QwtAxis::XBottom, new QwtDateScaleEngine(Qt::UTC));
        plot.axisScaleDraw(QwtAxis::XBottom)->setLabelRotation(0.0);
    } else {
        auto *draw = new SerialScaleDraw(d.labels);
        if (d.x.size() > 8) { // many serials: slanted, so neighbours do not overlap
            draw->setLabelRotation(-45.0);
            draw->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
        }
        plot.setAxisScaleDraw(QwtAxis::XBottom, draw);
        plot.setAxisScaleEngine(QwtAxis::XBottom, new QwtLinearScaleEngine);
        const double step = std::max(1.0, std::ceil(static_cast<double>(d.x.size()) / 25.0));
        plot.setAxisScale(QwtAxis::XBottom, -0.5, static_cast<double>(d.x.size()) - 0.5, step);
        plot.setAxisMaxMinor(QwtAxis::XBottom, 0);
    }

    const QColor value_colour = seriesColor(1), limit_colour = seriesColor(0), control_colour = seriesColor(7);
    if (!d.with_interval.isEmpty()) {
        auto *intervals = new QwtPlotIntervalCurve(QStringLiteral("interval"));
        QVector<QwtIntervalSample> samples;
        for (qsizetype i = 0; i < d.with_interval.size(); ++i)
            samples.push_back(QwtIntervalSample(d.x[d.with_interval[i]], d.lower_arcsec[i], d.upper_arcsec[i]));
        intervals->setSamples(samples);
        intervals->setStyle(QwtPlotIntervalCurve::NoCurve);
        auto *bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
        bar->setWidth(7);
        bar->setPen(QPen(value_colour.lighter(140), 1.0));
        intervals->setSymbol(bar);
        intervals->attach(&plot);
    }
    auto *values = new QwtPlotCurve(QStringLiteral("value"));
    values->setPen(value_colour, 1.0);
    values->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(value_colour), QPen(value_colour), QSize(6, 6)));
    values->setSamples(d.x, d.value_arcsec);
    values->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    values->attach(&plot);
    if (!d.with_limit.isEmpty()) {
        auto *limit = new QwtPlotCurve(QStringLiteral("limit"));
        limit->setPen(limit_colour, 1.5, Qt::DashLine);
        limit->setStyle(d.with_limit.size() == 1 ? QwtPlotCurve::Dots : QwtPlotCurve::Steps);
        limit->setCurveAttribute(QwtPlotCurve::Inverted, true); // a limit holds until the next session's
        limit->setSymbol(new QwtSymbol(QwtSymbol::HLine, QBrush(), QPen(limit_colour, 1.5), QSize(12, 2)));
        limit->setSamples(pick(d.x, d.with_limit), d.limit_arcsec);
        limit->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        limit->attach(&plot);
    }
    if (!d.out_of_control.isEmpty()) {
        auto *marked = new QwtPlotCurve(QStringLiteral("out of control"));
        marked->setStyle(QwtPlotCurve::NoCurve);
        marked->setSymbol(new QwtSymbol(QwtSymbol::XCross, QBrush(), QPen(limit_colour, 2.0), QSize(13, 13)));
        marked->setSamples(pick(d.x, d.out_of_control), pick(d.value_arcsec, d.out_of_control));
        marked->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        marked->attach(&plot);
    }
    addLevel(plot, d.mean_arcsec, QStringLiteral("mean %1").arg(d.mean_arcsec, 0, 'g', 4), control_colour,
             Qt::SolidLine, Qt::AlignLeft | Qt::AlignTop);
    addLevel(plot, d.upper_control_arcsec, QStringLiteral("mean + 3σ %1").arg(d.upper_control_arcsec, 0, 'g', 4),
             control_colour, Qt::DashDotLine, Qt::AlignRight | Qt::AlignTop);
    addLevel(plot, d.lower_control_arcsec, QStringLiteral("mean − 3σ %1").arg(d.lower_control_arcsec, 0, 'g', 4),
             control_colour, Qt::DashDotLine, Qt::AlignRight | Qt::AlignBottom);

    // Every value, interval end, limit and control limit inside the visible range.
    double lo = std::min(d.lower_control_arcsec, *std::min_element(d.value_arcsec.begin(), d.value_arcsec.end()));
    double hi = std::max(d.upper_control_arcsec, *std::max_element(d.value_arcsec.begin(), d.value_arcsec.end()));
    for (const QVector<double> *extra : {&d.lower_arcsec, &d.upper_arcsec, &d.limit_arcsec})
        for (double v : *extra) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    const double margin = hi > lo ? 0.08 * (hi - lo) : 1.0;
    plot.setAxisScale(QwtAxis::YLeft, lo - margin, hi + margin);
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
