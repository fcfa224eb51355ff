#include "ui/reviewer/session_overlay.h"

#include "ui/plots/plot_style.h"

#include <cmath>
#include <QCoreApplication>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

// The context of the overlay's texts.
class SessionOverlay {
    Q_DECLARE_TR_FUNCTIONS(SessionOverlay)
};

QVector<double> toVector(const std::vector<double> &values)
{
    return QVector<double>(values.begin(), values.end());
}

QVector<double> countingFrom1(std::size_t n)
{
    QVector<double> x;
    for (std::size_t i = 0; i < n; ++i)
        x.push_back(static_cast<double>(i + 1));
    return x;
}

void addTe(const CampaignResult &r, std::vector<OverlaySeries> &out)
{
    if (r.te_positions.empty())
        return;
    OverlaySeries s{SessionOverlay::tr("TE sigma per position"),
                    SessionOverlay::tr("position"),
                    SessionOverlay::tr("sigma, total (arcsec)"),
                    countingFrom1(r.te_positions.size()),
                    {}};
    for (const TePositionSummary &p : r.te_positions)
        s.y.push_back(std::hypot(p.sigma_x_px, p.sigma_y_px) * r.pixel_angle_arcsec);
    out.push_back(std::move(s));
}

void addStatic(const StaticTemporalError &te, std::vector<OverlaySeries> &out)
{
    if (te.time_s.empty())
        return;
    QVector<double> time_s;
    for (double t : te.time_s)
        time_s.push_back(t - te.time_s.front());
    const StaticAxisTemporalError *axes[3] = {&te.x, &te.y, &te.z};
    const char *titles[3] = {QT_TRANSLATE_NOOP("SessionOverlay", "Static TE: attitude error X"),
                             QT_TRANSLATE_NOOP("SessionOverlay", "Static TE: attitude error Y"),
                             QT_TRANSLATE_NOOP("SessionOverlay", "Static TE: attitude error Z")};
    for (int i = 0; i < 3; ++i)
        out.push_back({SessionOverlay::tr(titles[i]), SessionOverlay::tr("time since start (s)"),
                       SessionOverlay::tr("detrended error (arcsec)"), time_s,
                       toVector(axes[i]->residual_arcsec)});
}

void addHsfe(const HsfeResult &hsfe, std::vector<OverlaySeries> &out)
{
    if (hsfe.x)
        out.push_back({SessionOverlay::tr("HSFE S-curve, X axis"),
                       SessionOverlay::tr("sub-pixel phase (fraction of a pixel)"),
                       SessionOverlay::tr("fitted residual (px)"), toVector(hsfe.x->s_curve.curve_phase),
                       toVector(hsfe.x->s_curve.curve_px)});
    if (hsfe.y)
        out.push_back({SessionOverlay::tr("HSFE S-curve, Y axis"),
                       SessionOverlay::tr("sub-pixel phase (fraction of a pixel)"),
                       SessionOverlay::tr("fitted residual (px)"), toVector(hsfe.y->s_curve.curve_phase),
                       toVector(hsfe.y->s_curve.curve_px)});
}

void addLsfe(const LsfeResult &lsfe, std::vector<OverlaySeries> &out)
{
    if (lsfe.total.residual_arcsec.empty())
        return;
    out.push_back({SessionOverlay::tr("LSFE residual per position"), SessionOverlay::tr("position"),
                   SessionOverlay::tr("residual, total (arcsec)"),
                   countingFrom1(lsfe.total.residual_arcsec.size()), toVector(lsfe.total.residual_arcsec)});
}

} // namespace

std::vector<OverlaySeries> overlaySeriesOf(const ReviewedSession &session)
{
    std::vector<OverlaySeries> out;
    if (session.result) {
        const CampaignResult &r = *session.result;
        addTe(r, out);
        if (r.te_static)
            addStatic(*r.te_static, out);
        if (r.hsfe)
            addHsfe(*r.hsfe, out);
        if (r.lsfe)
            addLsfe(*r.lsfe, out);
    }
    if (!session.environment.empty()) {
        OverlaySeries lab{SessionOverlay::tr("Lab temperature"),
                          SessionOverlay::tr("time since the first reading (s)"),
                          SessionOverlay::tr("lab temperature (°C)"),
                          {},
                          {}};
        for (const EnvironmentRecord &e : session.environment) {
            lab.x.push_back(e.timestamp_s - session.environment.front().timestamp_s);
            lab.y.push_back(e.temperature_c);
        }
        out.push_back(std::move(lab));
    }
    return out;
}

std::vector<OverlayPlot> overlayPlots(const ReviewedSession &a, const ReviewedSession &b)
{
    const std::vector<OverlaySeries> of_b = overlaySeriesOf(b);
    std::vector<OverlayPlot> plots;
    for (OverlaySeries &series : overlaySeriesOf(a))
        for (const OverlaySeries &other : of_b)
            if (other.plot == series.plot) {
                const QString title = series.plot;
                plots.push_back({title, std::move(series), other});
                break;
            }
    return plots;
}

void buildOverlayPlot(QwtPlot &plot, const OverlayPlot &overlay, const QString &label_a,
                      const QString &label_b)
{
    resetPlot(plot, overlay.title, overlay.a.x_title, overlay.a.y_title);
    const OverlaySeries *sides[2] = {&overlay.a, &overlay.b};
    const QString labels[2] = {label_a, label_b};
    for (int i = 0; i < 2; ++i) {
        if (sides[i]->x.size() != sides[i]->y.size())
            throw std::invalid_argument("overlay plot \"" + overlay.title.toStdString() +
                                        "\": " + labels[i].toStdString() + " has " +
                                        std::to_string(sides[i]->x.size()) + " x values for " +
                                        std::to_string(sides[i]->y.size()) + " y values");
        auto *curve = new QwtPlotCurve(labels[i]);
        const QColor colour = seriesColor(i);
        curve->setPen(colour, 1.5);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        // Few points (the positions of a TE): marked, so each can be told from a line.
        if (sides[i]->x.size() <= 200)
            curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(5, 5)));
        curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, sides[i]->x.size() > 2000);
        curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        curve->setSamples(sides[i]->x, sides[i]->y);
        curve->attach(&plot);
    }
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
