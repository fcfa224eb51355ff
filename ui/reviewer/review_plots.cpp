#include "ui/reviewer/review_plots.h"

#include "ui/plots/environment_plot.h"
#include "ui/plots/lsfe_plots.h"
#include "ui/plots/rate_plots.h"
#include "ui/plots/sensitivity_plots.h"
#include "ui/plots/series_plots.h"
#include "ui/plots/te_plots.h"
#include "ui/plots/thermal_plots.h"

#include <QCoreApplication>

namespace starbench::ui {
namespace {

// lupdate files a free tr() call under its namespace, so the lookup uses that context.
QString tr(const char *text)
{
    return QCoreApplication::translate("starbench::ui", text);
}

void addTePlots(const std::shared_ptr<const ReviewedSession> &s, std::vector<ReviewPlot> &plots)
{
    const CampaignResult &r = *s->result;
    if (r.te_positions.empty())
        return;
    plots.push_back({tr("TE sigma map"), [s](QwtPlot &p) { buildTeSigmaMapPlot(p, s->result->te_positions); }});
    plots.push_back({tr("TE sigma map, X"),
                     [s](QwtPlot &p) { buildTeSigmaMapPlot(p, s->result->te_positions, TeSigmaComponent::X); }});
    plots.push_back({tr("TE sigma map, Y"),
                     [s](QwtPlot &p) { buildTeSigmaMapPlot(p, s->result->te_positions, TeSigmaComponent::Y); }});
    plots.push_back({tr("TE sigma per position"), [s](QwtPlot &p) { buildTeSigmaPerPositionPlot(p, s->result->te_positions); }});
    bool any_centroid = false;
    for (const std::vector<CentroidSample> &position : s->te_centroids)
        any_centroid = any_centroid || !position.empty();
    if (any_centroid)
        plots.push_back({tr("TE centroid scatter"), [s](QwtPlot &p) { buildTeDeviationScatterPlot(p, s->te_centroids); }});
}

void addHsfePlots(const std::shared_ptr<const ReviewedSession> &s, std::vector<ReviewPlot> &plots)
{
    const HsfeResult &hsfe = *s->result->hsfe;
    if (hsfe.routes.empty())
        return;
    plots.push_back({tr("HSFE residual along each route"), [s](QwtPlot &p) { buildHsfeResidualPlot(p, *s->result->hsfe); }});
    plots.push_back({tr("Spot energy along each route"), [s](QwtPlot &p) { buildHsfeEnergyPlot(p, *s->result->hsfe); }});
    if (hsfe.x)
        plots.push_back({tr("HSFE S-curve, X axis"), [s](QwtPlot &p) { buildHsfeSCurvePlot(p, *s->result->hsfe->x); }});
    if (hsfe.y)
        plots.push_back({tr("HSFE S-curve, Y axis"), [s](QwtPlot &p) { buildHsfeSCurvePlot(p, *s->result->hsfe->y); }});
}

void addLsfePlots(const std::shared_ptr<const ReviewedSession> &s, std::vector<ReviewPlot> &plots)
{
    const struct {
        LsfeComponentId id;
        const char *title;
    } surfaces[] = {{LsfeComponentId::Total, QT_TRANSLATE_NOOP("starbench::ui::ReviewPlots", "LSFE error surface, total")},
                    {LsfeComponentId::X, QT_TRANSLATE_NOOP("starbench::ui::ReviewPlots", "LSFE error surface, X")},
                    {LsfeComponentId::Y, QT_TRANSLATE_NOOP("starbench::ui::ReviewPlots", "LSFE error surface, Y")}};
    for (const auto &surface : surfaces) {
        const LsfeComponentId id = surface.id;
        plots.push_back({tr(surface.title), [s, id](QwtPlot &p) { buildLsfeSurfacePlot(p, *s->result->lsfe, id); }});
    }
    plots.push_back({tr("LSFE residual map"), [s](QwtPlot &p) { buildLsfeResidualMapPlot(p, *s->result->lsfe); }});
    plots.push_back({tr("LSFE error vectors"), [s](QwtPlot &p) { buildLsfeErrorVectorPlot(p, *s->result->lsfe); }});
}

} // namespace

std::vector<ReviewPlot> reviewPlots(const std::shared_ptr<const ReviewedSession> &session)
{
    std::vector<ReviewPlot> plots;
    if (!session)
        return plots;
    if (session->result) {
        const CampaignResult &r = *session->result;
        addTePlots(session, plots);
        if (r.te_static)
            plots.push_back({tr("Attitude error series"),
                             [session](QwtPlot &p) { buildAttitudeResidualPlot(p, *session->result->te_static); }});
        if (r.hsfe)
            addHsfePlots(session, plots);
        if (r.lsfe)
            addLsfePlots(session, plots);
        if (r.sensitivity && !r.sensitivity->magnitudes.empty()) {
            plots.push_back({tr("Detection against magnitude"),
                             [session](QwtPlot &p) { buildSensitivityDetectionPlot(p, *session->result->sensitivity); }});
            plots.push_back({tr("NEA against magnitude"),
                             [session](QwtPlot &p) { buildSensitivityNeaPlot(p, *session->result->sensitivity); }});
        }
        if (r.rate && !r.rate->rates.empty()) {
            plots.push_back({tr("Error against rate"),
                             [session](QwtPlot &p) { buildRateErrorPlot(p, *session->result->rate); }});
            plots.push_back({tr("Noise against rate"),
                             [session](QwtPlot &p) { buildRateNoisePlot(p, *session->result->rate); }});
            plots.push_back({tr("Tracking against rate"),
                             [session](QwtPlot &p) { buildRateTrackingPlot(p, *session->result->rate); }});
        }
        if (r.thermal) {
            plots.push_back({tr("Bias X against temperature"), [session](QwtPlot &p) {
                                 buildThermalBiasPlot(p, *session->result->thermal, ThermalAxisChoice::X);
                             }});
            plots.push_back({tr("Bias Y against temperature"), [session](QwtPlot &p) {
                                 buildThermalBiasPlot(p, *session->result->thermal, ThermalAxisChoice::Y);
                             }});
        }
    }
    if (!session->environment.empty())
        plots.push_back({tr("Lab conditions"),
                         [session](QwtPlot &p) { buildEnvironmentPlot(p, session->environment, session->lab_limits); }});
    return plots;
}

} // namespace starbench::ui
