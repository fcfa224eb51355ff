#include "core/campaign/campaign_checks.h"
#include "ui/plots/lsfe_plots.h"
#include "ui/plots/series_plots.h"
#include "ui/plots/te_plots.h"
#include "ui/report/report_format.h"
#include "ui/report/report_model.h"
#include "ui/report/report_rate.h"
#include "ui/report/report_sensitivity.h"
#include "ui/report/report_thermal.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>

namespace starbench::ui {
namespace {

const QString kDash = QStringLiteral("—");

// The reported figures (resultFigures: one list of names, labels and levels for every
// output) whose quantity starts with one of the prefixes, in report order.
std::vector<ResultFigure> figuresOf(const CampaignResult &r, std::initializer_list<const char *> prefixes)
{
    std::vector<ResultFigure> out;
    for (ResultFigure &f : resultFigures(r))
        for (const char *prefix : prefixes)
            if (f.quantity.rfind(prefix, 0) == 0) {
                out.push_back(std::move(f));
                break;
            }
    return out;
}

ReportTable figureTable(const QString &caption, const std::vector<ResultFigure> &figures,
                        std::span<const SpecificationCheck> checks)
{
    ReportTable table{caption,
                      {QStringLiteral("Quantity"), QStringLiteral("ECSS term"), QStringLiteral("Value (arcsec)"),
                       QStringLiteral("Level"), QStringLiteral("Confidence interval (arcsec)"), QStringLiteral("dof"),
                       QStringLiteral("Limit (arcsec)"), QStringLiteral("Result")},
                      {}};
    for (const ResultFigure &f : figures) {
        const SpecificationCheck *check = findCheck(checks, f.quantity);
        QString limit = kDash;
        if (check)
            limit = check->level == f.level ? formatArcsec(check->limit_arcsec)
                                            : QStringLiteral("%1 (against the %2 value %3)")
                                                  .arg(formatArcsec(check->limit_arcsec), sigmaLevelLabel(check->level),
                                                       formatArcsec(check->value_arcsec));
        std::vector<ReportCell> row{{QString::fromStdString(f.label)},
                                    {QString::fromStdString(f.ecss_term)},
                                    {formatArcsec(f.value_arcsec)},
                                    {sigmaLevelLabel(f.level)},
                                    {f.has_interval ? formatInterval(f.interval_arcsec) : kDash},
                                    {f.degrees_of_freedom ? formatDegreesOfFreedom(*f.degrees_of_freedom) : kDash},
                                    {limit}};
        if (check)
            row.push_back({checkVerdict(*check), check->pass ? ReportTone::Good : ReportTone::Bad});
        else
            row.push_back({QStringLiteral("no limit")});
        table.rows.push_back(std::move(row));
    }
    return table;
}

QString axisLetter(RouteAxis axis) { return axis == RouteAxis::X ? QStringLiteral("X") : QStringLiteral("Y"); }

ReportSection teSingleSection(const CampaignResult &r)
{
    const SingleStarTemporalError &te = *r.te_single;
    const QString n = QString::number(te.equivalent_star_count);
    ReportSection section{QStringLiteral("Temporal error, single-star method (ECSS: %1)").arg(kEcssTemporalNoise), {}};
    section.addTable(figureTable(QStringLiteral("TE = IFOV × 3σ per axis; %1 stars: formula 13").arg(n),
                                 figuresOf(r, {"te_single.", "te_equivalent."}), r.checks));
    section.addTable(ReportTable{
        QStringLiteral("Centroid noise"),
        {QStringLiteral("Axis"), QStringLiteral("mean σ (px)"), QStringLiteral("positions"),
         QStringLiteral("min samples per position"), QStringLiteral("pixel angle (arcsec)")},
        {{{QStringLiteral("X")}, {formatPx(te.mean_sigma_x_px)}, {QString::number(te.position_count)},
          {QString::number(te.min_samples_per_position)}, {formatArcsec(r.pixel_angle_arcsec)}},
         {{QStringLiteral("Y")}, {formatPx(te.mean_sigma_y_px)}, {QString::number(te.position_count)},
          {QString::number(te.min_samples_per_position)}, {formatArcsec(r.pixel_angle_arcsec)}}}});
    if (!r.te_positions.empty()) {
        const std::vector<TePositionSummary> *positions = &r.te_positions;
        section.addPlot(ReportPlot{QStringLiteral("TE sigma map"),
                                            QStringLiteral("σ of every position at its mean centroid on the detector."),
                                            [positions](QwtPlot &plot) { buildTeSigmaMapPlot(plot, *positions); }});
        section.addPlot(ReportPlot{QStringLiteral("TE sigma per position"),
                                            QStringLiteral("σx and σy of every position: the spread behind the mean σ."),
                                            [positions](QwtPlot &plot) { buildTeSigmaPerPositionPlot(plot, *positions); }});
    }
    return section;
}

ReportSection teStaticSection(const CampaignResult &r)
{
    const StaticTemporalError &te = *r.te_static;
    ReportSection section{QStringLiteral("Temporal error, static star simulator (ECSS: %1)").arg(kEcssTemporalNoise), {}};
    section.addTable(figureTable(QStringLiteral("TE = 3σ of the detrended attitude error per axis"),
                                 figuresOf(r, {"te_static."}), r.checks));
    ReportTable details{QStringLiteral("Attitude series"),
                        {QStringLiteral("Axis"), QStringLiteral("σ (arcsec)"), QStringLiteral("samples"),
                         QStringLiteral("sample rate (Hz)"), QStringLiteral("trend order"), QStringLiteral("stars per sample")},
                        {}};
    const StaticAxisTemporalError *axes[3] = {&te.x, &te.y, &te.z};
    const char *names[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i)
        details.rows.push_back({{QString::fromLatin1(names[i])}, {formatArcsec(axes[i]->sigma_arcsec)},
                                {QString::number(te.sample_count)}, {formatNumber(te.sample_rate_hz, 2)},
                                {QString::number(te.polynomial_order)}, {QString::number(r.te_static_star_count)}});
    section.addTable(std::move(details));
    const StaticTemporalError *series = &te;
    section.addPlot(ReportPlot{QStringLiteral("Attitude error series"),
                                        QStringLiteral("X, Y, Z attitude error after removing the fitted trend."),
                                        [series](QwtPlot &plot) { buildAttitudeResidualPlot(plot, *series); }});
    return section;
}

// The drift a part's reference visits measured, and the warnings about it.
void addDrift(ReportSection &section, const CampaignResult &r, const char *part)
{
    const auto it = std::find_if(r.drift.begin(), r.drift.end(), [part](const PartDrift &d) { return d.part == part; });
    if (it == r.drift.end())
        return;
    const PartDrift &d = *it;
    const double scale = r.pixel_angle_arcsec;
    auto slope = [scale](const DriftSlope &s) {
        return s.estimated ? QStringLiteral("%1 ± %2").arg(formatArcsec(s.px_per_unit * scale),
                                                          formatArcsec(s.standard_error * scale))
                           : kDash;
    };
    if (d.visits >= 2) {
        ReportTable table{QStringLiteral("Drift of the reference position over the part (%1 visits)").arg(d.visits),
                          {QStringLiteral("Axis"), QStringLiteral("span (arcsec)"), QStringLiteral("against time (arcsec/h)"),
                           QStringLiteral("against sensor temperature (arcsec/°C)")},
                          {}};
        for (const auto &[name, axis] : {std::pair{"X", &d.x}, std::pair{"Y", &d.y}})
            table.rows.push_back({{QString::fromLatin1(name)}, {formatArcsec(axis->span_px * scale)},
                                  {slope(axis->per_hour)}, {slope(axis->per_celsius)}});
        section.addTable(std::move(table));
    }
    QString text = d.visits < 2 ? QStringLiteral("The drift was not measured (%1 reference visits).").arg(d.visits)
                   : d.removed ? QStringLiteral("The drift, linear between visits, was taken out of every point.")
                               : QStringLiteral("The drift was measured and not taken out (drift.remove_%1=false%2).")
                                     .arg(QString::fromStdString(d.part),
                                          d.part == "hsfe" ? QStringLiteral(", the default: each route's trend takes out "
                                                                            "a drift that is slow against the route")
                                                           : QString());
    if (std::isfinite(d.lab_temperature_range_c))
        text += QStringLiteral(" Lab temperature range %1 °C").arg(formatNumber(d.lab_temperature_range_c, 2));
    if (std::isfinite(d.sensor_temperature_range_c))
        text += QStringLiteral(", sensor %1 °C.").arg(formatNumber(d.sensor_temperature_range_c, 2));
    if (d.residual_time_correlation_x && d.residual_time_correlation_y)
        text += QStringLiteral(" Correlation of the surface residuals with time: X %1, Y %2.")
                    .arg(formatNumber(*d.residual_time_correlation_x, 3), formatNumber(*d.residual_time_correlation_y, 3));
    section.addParagraph(ReportParagraph{text});
    for (const std::string &w : d.warnings)
        section.addParagraph(ReportParagraph{QStringLiteral("Warning: %1.").arg(QString::fromStdString(w)),
                                             ReportTone::Caution});
}

ReportSection hsfeSection(const CampaignResult &r)
{
    const HsfeResult &hsfe = *r.hsfe;
    ReportSection section{QStringLiteral("High spatial frequency error (ECSS: %1)").arg(kEcssPixelSpatialError), {}};
    ReportTable axes_table{QStringLiteral("Per axis"),
                           {QStringLiteral("Axis"), QStringLiteral("routes"), QStringLiteral("σ (px)"),
                            QStringLiteral("S-curve amplitude A1 (px)"), QStringLiteral("S-curve phase ψ1 (rad)"),
                            QStringLiteral("scatter about the S-curve (px)")},
                           {}};
    for (const std::optional<HsfeAxisResult> *axis : {&hsfe.x, &hsfe.y}) {
        if (!*axis)
            continue;
        const HsfeAxisResult &a = **axis;
        const QString letter = axisLetter(a.axis);
        const bool has_harmonic = !a.s_curve.amplitude_px.empty();
        axes_table.rows.push_back({{letter}, {QString::number(a.route_indices.size())}, {formatPx(a.sigma_px)},
                                   {has_harmonic ? formatPx(a.s_curve.amplitude_px[0]) : kDash},
                                   {has_harmonic ? formatNumber(a.s_curve.phase_rad[0], 3) : kDash},
                                   {formatPx(a.s_curve.residual_rms_px)}});
    }
    section.addTable(figureTable(QStringLiteral("HSFE = IFOV × 3σ of the detrended route residuals"),
                                 figuresOf(r, {"hsfe."}), r.checks));
    section.addTable(std::move(axes_table));
    ReportTable routes{QStringLiteral("Routes"),
                       {QStringLiteral("Route"), QStringLiteral("axis"), QStringLiteral("steps"),
                        QStringLiteral("RMS (px)"), QStringLiteral("dof")},
                       {}};
    for (std::size_t i = 0; i < hsfe.routes.size(); ++i)
        routes.rows.push_back({{QString::number(i + 1)}, {axisLetter(hsfe.routes[i].axis)},
                               {QString::number(hsfe.routes[i].position_px.size())}, {formatPx(hsfe.routes[i].rms_px)},
                               {QString::number(hsfe.routes[i].degrees_of_freedom)}});
    section.addTable(std::move(routes));
    const HsfeResult *data = &hsfe;
    section.addPlot(ReportPlot{QStringLiteral("HSFE residual along each route"),
                                        QStringLiteral("Centroid minus commanded position after the route's trend."),
                                        [data](QwtPlot &plot) { buildHsfeResidualPlot(plot, *data); }});
    section.addPlot(ReportPlot{QStringLiteral("Spot energy along each route"),
                                        QStringLiteral("Signal above background at every step."),
                                        [data](QwtPlot &plot) { buildHsfeEnergyPlot(plot, *data); }});
    for (const std::optional<HsfeAxisResult> *axis : {&hsfe.x, &hsfe.y})
        if (*axis) {
            const HsfeAxisResult *a = &**axis;
            section.addPlot(ReportPlot{QStringLiteral("HSFE S-curve, %1 axis").arg(axisLetter(a->axis)),
                                                QStringLiteral("Residuals folded over the sub-pixel phase, with the fitted model."),
                                                [a](QwtPlot &plot) { buildHsfeSCurvePlot(plot, *a); }});
        }
    addDrift(section, r, "hsfe");
    return section;
}


QString parameterLabel(const std::string &name)
{
    if (name == "focal_length")
        return QStringLiteral("focal length");
    if (name == "principal_point_x")
        return QStringLiteral("principal point x");
    if (name == "principal_point_y")
        return QStringLiteral("principal point y");
    if (name == "rotation_x")
        return QStringLiteral("mounting rotation about X");
    if (name == "rotation_y")
        return QStringLiteral("mounting rotation about Y");
    if (name == "rotation_z")
        return QStringLiteral("mounting rotation about Z");
    return QString::fromStdString(name);
}

// The camera the errors were measured against: every estimate with its standard error, the
// principal point's treatment and why, the largest correlations and the condition number.
void addCameraEstimate(ReportSection &section, const CameraCalibration &c)
{
    ReportTable estimates{QStringLiteral("Camera estimated from the grid (1σ standard errors)"),
                          {QStringLiteral("Parameter"), QStringLiteral("Estimate"), QStringLiteral("Standard error"),
                           QStringLiteral("Unit")},
                          {}};
    for (const CalibrationParameter &p : c.parameters)
        estimates.rows.push_back({{parameterLabel(p.name)}, {formatNumber(p.value, 4)}, {formatNumber(p.std_error, 4)},
                                  {QString::fromStdString(p.unit)}});
    section.addTable(std::move(estimates));
    const ParameterCorrelation &why = c.principal_point_rotation_correlation;
    const QString pair = QStringLiteral("%1 with %2: %3")
                             .arg(parameterLabel(why.first), parameterLabel(why.second), formatNumber(why.correlation, 5));
    QString text = c.principal_point_estimated
                       ? QStringLiteral("The principal point was estimated (lsfe.principal_point=%1; correlation with "
                                        "the mounting rotation in the full model %2).")
                             .arg(QString::fromLatin1(principalPointModeName(c.principal_point_mode)), pair)
                       : QStringLiteral("The principal point was held at (%1, %2) px (lsfe.principal_point=%3): the "
                                        "grid cannot separate it from the mounting rotation (full model %4), which "
                                        "takes up a constant offset instead.")
                             .arg(formatNumber(c.estimated.principal_point_px.x(), 3),
                                  formatNumber(c.estimated.principal_point_px.y(), 3),
                                  QString::fromLatin1(principalPointModeName(c.principal_point_mode)), pair);
    QStringList largest;
    for (const ParameterCorrelation &r : c.largest_correlations)
        largest << QStringLiteral("%1 / %2 %3").arg(parameterLabel(r.first), parameterLabel(r.second),
                                                   formatNumber(r.correlation, 5));
    text += QStringLiteral(" Largest correlations between the estimates: %1. Condition number of the normal matrix %2; "
                           "residual RMS %3 px before, %4 px after the estimation.")
                .arg(largest.join(QStringLiteral("; ")), formatNumber(c.normal_matrix_condition_number, 1),
                     formatNumber(c.rms_residual_before_px, 4), formatNumber(c.rms_residual_after_px, 4));
    section.addParagraph(ReportParagraph{text});
}

ReportSection lsfeSection(const CampaignResult &r)
{
    const LsfeResult &lsfe = *r.lsfe;
    ReportSection section{QStringLiteral("Low spatial frequency error (ECSS: %1) and %2").arg(kEcssFovSpatialError, kEcssBias), {}};
    section.addTable(figureTable(QStringLiteral("LSFE = √(σ² − T²) of the error over the field (formula 12, 1σ; "
                                                "and × 3 at 3σ); bias = its mean"),
                                 figuresOf(r, {"lsfe.", "lsfe_3sigma.", "bias."}), r.checks));
    ReportTable components{QStringLiteral("Error over the field (formulas 8-12)"),
                           {QStringLiteral("Component"), QStringLiteral("bias BE (arcsec)"), QStringLiteral("σ (arcsec)"),
                            QStringLiteral("T (arcsec)"), QStringLiteral("T interval (arcsec)"), QStringLiteral("LSFE (arcsec)")},
                           {}};
    for (const LsfeComponentId id : {LsfeComponentId::Total, LsfeComponentId::X, LsfeComponentId::Y}) {
        const LsfeComponent &c = lsfeComponent(lsfe, id);
        components.rows.push_back({{QString::fromLatin1(lsfeComponentName(id))}, {formatArcsec(c.bias.inArcseconds())},
                                   {formatArcsec(c.sigma.inArcseconds())}, {formatArcsec(c.t.inArcseconds())},
                                   {formatInterval(c.t_arcsec)}, {formatArcsec(c.lsfe.inArcseconds())}});
    }
    section.addTable(std::move(components));
    QString grid = QStringLiteral("%1 positions × %2 centroids; surface order %3 (%4 coefficients, condition number %5); "
                                  "temporal noise during the run δx %6 arcsec, δy %7 arcsec; ")
                       .arg(lsfe.position_count)
                       .arg(lsfe.samples_per_position)
                       .arg(lsfe.surface_order)
                       .arg(lsfe.surface_coefficient_count)
                       .arg(formatNumber(lsfe.surface_condition_number, 1), formatArcsec(lsfe.delta_x.inArcseconds()),
                            formatArcsec(lsfe.delta_y.inArcseconds()));
    grid += lsfe.calibration ? QStringLiteral("camera estimated from the grid (below).")
                             : QStringLiteral("nominal camera as mounted (not estimated).");
    section.addParagraph(ReportParagraph{grid});
    if (lsfe.calibration)
        addCameraEstimate(section, *lsfe.calibration);
    const LsfeResult *data = &lsfe;
    section.addPlot(ReportPlot{QStringLiteral("LSFE error surface"),
                                        QStringLiteral("The fitted surface of the total angle error over the table angles."),
                                        [data](QwtPlot &plot) { buildLsfeSurfacePlot(plot, *data, LsfeComponentId::Total); }});
    section.addPlot(ReportPlot{QStringLiteral("LSFE residual map"),
                                        QStringLiteral("What the surface leaves at every position (δθ, formula 11)."),
                                        [data](QwtPlot &plot) { buildLsfeResidualMapPlot(plot, *data, LsfeComponentId::Total); }});
    section.addPlot(ReportPlot{QStringLiteral("LSFE error vectors"),
                                        QStringLiteral("Measured minus predicted direction (θx, θy) at every position."),
                                        [data](QwtPlot &plot) { buildLsfeErrorVectorPlot(plot, *data); }});
    addDrift(section, r, "lsfe");
    return section;
}

ReportSection budgetSection(const CampaignResult &r)
{
    const ErrorBudget &b = *r.budget;
    const QString n = QString::number(b.star_count);
    ReportSection section{QStringLiteral("Error budget"), {}};
    const bool paper = r.options.combination_convention == CombinationConvention::Paper;
    section.addTable(figureTable(
        QStringLiteral("Single star: formula 14 (root sum square); %1 stars: formula 15; Z from the star geometry. %2")
            .arg(n, paper ? QStringLiteral("The paper's convention: 3σ TE and HSFE with the 1σ LSFE of formula 12, "
                                           "so these figures are of a mixed level.")
                          : QStringLiteral("Every term at 3σ (the LSFE as 3 × formula 12).")),
        figuresOf(r, {"combined.", "n_star."}), r.checks));
    for (const ResultFigure &f : figuresOf(r, {"n_star."}))
        if (f.model_based)
            section.addParagraph(ReportParagraph{
                QStringLiteral("%1 is a model, not a measurement (no interval): %2.")
                    .arg(QString::fromStdString(f.label), QString::fromStdString(f.model)),
                ReportTone::Caution});
    section.addParagraph(ReportParagraph{
        QStringLiteral("Rule of thumb for Z (5-8 × X/Y): %1 to %2 arcsec; the geometry's Z is %3 it.")
            .arg(formatArcsec(b.roll_rule_low.inArcseconds()), formatArcsec(b.roll_rule_high.inArcseconds()),
                 b.geometry_roll_within_rule ? QStringLiteral("within") : QStringLiteral("outside")),
        b.geometry_roll_within_rule ? ReportTone::Normal : ReportTone::Caution});
    return section;
}

} // namespace

// Which table position the part took: the recorded readback or the commanded angles.
static void addTableReference(ReportSection &section, const std::optional<ReferenceUse> &use)
{
    if (use)
        section.addParagraph(ReportParagraph{
            QStringLiteral("Table reference: %1.").arg(QString::fromStdString(use->describe()))});
}

void appendResultSections(const CampaignResult &result, std::vector<ReportSection> &sections)
{
    if (result.te_single) {
        sections.push_back(teSingleSection(result));
        addTableReference(sections.back(), result.te_reference);
    }
    if (result.te_static) {
        sections.push_back(teStaticSection(result));
        addTableReference(sections.back(), result.te_static_reference);
    }
    if (result.hsfe) {
        sections.push_back(hsfeSection(result));
        addTableReference(sections.back(), result.hsfe_reference);
    }
    if (result.lsfe) {
        sections.push_back(lsfeSection(result));
        addTableReference(sections.back(), result.lsfe_reference);
    }
    if (result.budget)
        sections.push_back(budgetSection(result));
    if (result.sensitivity)
        sections.push_back(sensitivitySection(result));
    if (result.rate)
        sections.push_back(rateSection(result));
    if (result.thermal)
        sections.push_back(thermalSection(result));
}

} // namespace starbench::ui
