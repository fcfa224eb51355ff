#include "ui/wizard/analysis_plots_view.h"

#include "ui/plots/plot_interaction.h"
#include "ui/plots/lsfe_plots.h"
#include "ui/plots/rate_plots.h"
#include "ui/plots/sensitivity_plots.h"
#include "ui/plots/series_plots.h"
#include "ui/plots/te_plots.h"
#include "ui/plots/thermal_plots.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>
#include <functional>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

struct PlotKind {
    QString key;
    const char *title;
    std::function<bool(const AnalysisSnapshot &)> available;
    std::function<void(QwtPlot &, const AnalysisSnapshot &)> build;
};

bool anyCentroid(const AnalysisSnapshot &s)
{
    for (const auto &position : s.te_centroids)
        if (!position.empty())
            return true;
    return false;
}

const std::vector<PlotKind> &plotKinds()
{
    static const std::vector<PlotKind> kinds{
        {QStringLiteral("te-sigma"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "TE sigma per position"),
         [](const AnalysisSnapshot &s) { return !s.result.te_positions.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildTeSigmaPerPositionPlot(p, s.result.te_positions); }},
        {QStringLiteral("te-scatter"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "TE centroid scatter"),
         anyCentroid, [](QwtPlot &p, const AnalysisSnapshot &s) { buildTeDeviationScatterPlot(p, s.te_centroids); }},
        {QStringLiteral("te-map"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "TE sigma map"),
         [](const AnalysisSnapshot &s) { return !s.result.te_positions.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildTeSigmaMapPlot(p, s.result.te_positions); }},
        {QStringLiteral("attitude"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Attitude error series"),
         [](const AnalysisSnapshot &s) { return s.result.te_static.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildAttitudeResidualPlot(p, *s.result.te_static); }},
        {QStringLiteral("hsfe-residual"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "HSFE residual along each route"),
         [](const AnalysisSnapshot &s) { return s.result.hsfe && !s.result.hsfe->routes.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildHsfeResidualPlot(p, *s.result.hsfe); }},
        {QStringLiteral("hsfe-scurve-x"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "HSFE S-curve, X axis"),
         [](const AnalysisSnapshot &s) { return s.result.hsfe && s.result.hsfe->x; },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildHsfeSCurvePlot(p, *s.result.hsfe->x); }},
        {QStringLiteral("hsfe-scurve-y"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "HSFE S-curve, Y axis"),
         [](const AnalysisSnapshot &s) { return s.result.hsfe && s.result.hsfe->y; },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildHsfeSCurvePlot(p, *s.result.hsfe->y); }},
        {QStringLiteral("lsfe-vectors"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "LSFE error vectors"),
         [](const AnalysisSnapshot &s) { return s.result.lsfe.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildLsfeErrorVectorPlot(p, *s.result.lsfe); }},
        {QStringLiteral("lsfe-residual"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "LSFE residual map"),
         [](const AnalysisSnapshot &s) { return s.result.lsfe.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildLsfeResidualMapPlot(p, *s.result.lsfe); }},
        // The fitted surface of a few points says little: shown for the final result only.
        {QStringLiteral("lsfe-surface"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "LSFE error surface"),
         [](const AnalysisSnapshot &s) { return s.final && s.result.lsfe.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildLsfeSurfacePlot(p, *s.result.lsfe); }},
        {QStringLiteral("sensitivity-detection"),
         QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Detection against magnitude"),
         [](const AnalysisSnapshot &s) { return s.result.sensitivity && !s.result.sensitivity->magnitudes.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildSensitivityDetectionPlot(p, *s.result.sensitivity); }},
        {QStringLiteral("sensitivity-nea"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "NEA against magnitude"),
         [](const AnalysisSnapshot &s) { return s.result.sensitivity && !s.result.sensitivity->magnitudes.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildSensitivityNeaPlot(p, *s.result.sensitivity); }},
        {QStringLiteral("rate-error"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Error against rate"),
         [](const AnalysisSnapshot &s) { return s.result.rate && !s.result.rate->rates.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildRateErrorPlot(p, *s.result.rate); }},
        {QStringLiteral("rate-noise"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Noise against rate"),
         [](const AnalysisSnapshot &s) { return s.result.rate && !s.result.rate->rates.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildRateNoisePlot(p, *s.result.rate); }},
        {QStringLiteral("rate-tracking"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Tracking against rate"),
         [](const AnalysisSnapshot &s) { return s.result.rate && !s.result.rate->rates.empty(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildRateTrackingPlot(p, *s.result.rate); }},
        {QStringLiteral("thermal-bias-x"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Bias X against temperature"),
         [](const AnalysisSnapshot &s) { return s.result.thermal.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildThermalBiasPlot(p, *s.result.thermal, ThermalAxisChoice::X); }},
        {QStringLiteral("thermal-bias-y"), QT_TRANSLATE_NOOP("starbench::ui::AnalysisPlotsView", "Bias Y against temperature"),
         [](const AnalysisSnapshot &s) { return s.result.thermal.has_value(); },
         [](QwtPlot &p, const AnalysisSnapshot &s) { buildThermalBiasPlot(p, *s.result.thermal, ThermalAxisChoice::Y); }},
    };
    return kinds;
}

} // namespace

AnalysisPlotsView::AnalysisPlotsView(QWidget *parent) : QWidget(parent)
{
    caption_ = new QLabel(this);
    caption_->setObjectName(QStringLiteral("analysisCaption"));
    caption_->setWordWrap(true);
    problems_ = new QLabel(this);
    problems_->setObjectName(QStringLiteral("analysisProblems"));
    problems_->setWordWrap(true);
    problems_->setStyleSheet(QStringLiteral("color: #806000"));
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("analysisTabs"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(caption_);
    layout->addWidget(tabs_, 1);
    layout->addWidget(problems_);
    caption_->setText(tr("Analysis plots appear once enough steps are recorded."));
}

void AnalysisPlotsView::showSnapshot(const AnalysisSnapshot &snapshot)
{
    QElapsedTimer clock;
    clock.start();
    QStringList problems;
    for (const std::string &p : snapshot.part_problems)
        problems << (snapshot.final ? QString() : tr("Not yet: ")) + QString::fromStdString(p);
    int tab = 0;
    for (const PlotKind &kind : plotKinds()) {
        auto it = shown_.find(kind.key);
        if (!kind.available(snapshot)) {
            if (it != shown_.end()) {
                tabs_->removeTab(tabs_->indexOf(it->second.plot));
                delete it->second.plot;
                shown_.erase(it);
            }
            continue;
        }
        const bool created = it == shown_.end();
        Shown shown = created ? Shown{new QwtPlot, nullptr} : it->second;
        try {
            kind.build(*shown.plot, snapshot);
        } catch (const std::exception &e) {
            problems << tr("%1: cannot be drawn (%2)").arg(tr(kind.title), QString::fromUtf8(e.what()));
            if (created)
                delete shown.plot;
            else
                ++tab;  // the last good drawing stays
            continue;
        }
        if (created) {
            shown.plot->setObjectName(QStringLiteral("analysisPlot:") + kind.key);
            tabs_->insertTab(tab, shown.plot, tr(kind.title));
            shown.zoom = new LivePlotView(*shown.plot);
            shown_[kind.key] = shown;
        } else {
            shown.zoom->update();
        }
        ++tab;
    }
    if (snapshot.final)
        caption_->setText(tr("Final result, %1 of %2 steps recorded.").arg(snapshot.steps_recorded).arg(snapshot.steps_total));
    else
        caption_->setText(tr("Provisional: so far, %1 of %2 steps (analysed in %3 ms).")
                              .arg(snapshot.steps_recorded)
                              .arg(snapshot.steps_total)
                              .arg(snapshot.compute_ms, 0, 'f', 0));
    problems_->setText(problems.join(QLatin1Char('\n')));
    last_rebuild_ms_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

QStringList AnalysisPlotsView::plotKeys() const
{
    QStringList keys;
    for (int i = 0; i < tabs_->count(); ++i)
        keys << tabs_->widget(i)->objectName().mid(QStringLiteral("analysisPlot:").size());
    return keys;
}

QwtPlot *AnalysisPlotsView::plot(const QString &key) const
{
    const auto it = shown_.find(key);
    return it == shown_.end() ? nullptr : it->second.plot;
}

QString AnalysisPlotsView::caption() const
{
    return caption_->text();
}

} // namespace starbench::ui
