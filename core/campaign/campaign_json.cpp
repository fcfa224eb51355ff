#include "core/campaign/campaign_json.h"

#include "core/campaign/analysis_options.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace starbench {
namespace {

// The unit a stored figure or check names, as one of the static names figures carry;
// `fallback` when it names none (older results).
const char *storedUnit(const QString &unit, const char *fallback)
{
    for (const char *known : {"arcsec", "mag", "ms", "deg/s", "arcsec/degC"})
        if (unit == QLatin1String(known))
            return known;
    return fallback;
}

QString q(const std::string &s) { return QString::fromStdString(s); }


QJsonObject figureJson(const ResultFigure &f)
{
    QJsonObject o{{"quantity", q(f.quantity)},
                  {"label", q(f.label)},
                  {"ecss_term", q(f.ecss_term)},
                  {"value_arcsec", f.value_arcsec},
                  {"sigma_level", sigmaLevelName(f.level)}};
    if (f.magnitude)
        o.insert("magnitude", true);
    // value_arcsec holds another unit's value for a few figures (a magnitude, a lag in ms,
    // a rate in deg/s), as its unit says.
    if (std::string_view(f.unit) != "arcsec")
        o.insert("unit", QString::fromLatin1(f.unit));
    if (f.at_least)
        o.insert("at_least", true);
    if (f.model_based) {
        o.insert("model_based", true);
        o.insert("model", q(f.model));
    }
    if (f.has_interval)
        o.insert("interval_arcsec", QJsonObject{{"lower", f.interval_arcsec.lower},
                                                {"upper", f.interval_arcsec.upper},
                                                {"level", f.interval_arcsec.level}});
    return o;
}

// The layout the roll figure was computed from, stated: its source and every direction.
QJsonObject starLayoutJson(const StarLayout &layout, const GeometricAttitudeError &geometry)
{
    QJsonArray directions;
    for (const Eigen::Vector3d &d : geometry.star_directions)
        directions.append(QJsonArray{d.x(), d.y(), d.z()});
    QJsonObject o{{"source", layout.source == StarLayoutSource::Uniform ? "uniform" : "file"},
                  {"stars", static_cast<int>(geometry.star_directions.size())},
                  {"directions", directions}};
    if (layout.source == StarLayoutSource::Uniform)
        o.insert("seed", QString::number(layout.seed));
    else
        o.insert("name", q(layout.name));
    return o;
}

// A number, or null where it is not known (NaN).
QJsonValue numberOrNull(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonValue slopeJson(const DriftSlope &slope, double pixel_angle_arcsec)
{
    if (!slope.estimated)
        return QJsonValue(QJsonValue::Null);
    return QJsonObject{{"value", slope.px_per_unit * pixel_angle_arcsec},
                       {"standard_error", slope.standard_error * pixel_angle_arcsec}};
}

QJsonObject driftAxisJson(const DriftAxisSummary &axis, double pixel_angle_arcsec)
{
    return {{"span_arcsec", axis.span_px * pixel_angle_arcsec},
            {"arcsec_per_hour", slopeJson(axis.per_hour, pixel_angle_arcsec)},
            {"arcsec_per_c", slopeJson(axis.per_celsius, pixel_angle_arcsec)}};
}

QJsonObject driftJson(const PartDrift &pd, double pixel_angle_arcsec)
{
    QJsonArray warnings;
    for (const std::string &w : pd.warnings)
        warnings.append(QString::fromStdString(w));
    QJsonObject o{{"part", QString::fromStdString(pd.part)},
                  {"reference_visits", pd.visits},
                  {"removed", pd.removed},
                  {"lab_temperature_range_c", numberOrNull(pd.lab_temperature_range_c)},
                  {"sensor_temperature_range_c", numberOrNull(pd.sensor_temperature_range_c)},
                  {"warnings", warnings}};
    if (pd.visits >= 2) {
        o.insert("x", driftAxisJson(pd.x, pixel_angle_arcsec));
        o.insert("y", driftAxisJson(pd.y, pixel_angle_arcsec));
    }
    if (pd.residual_time_correlation_x)
        o.insert("residual_time_correlation_x", *pd.residual_time_correlation_x);
    if (pd.residual_time_correlation_y)
        o.insert("residual_time_correlation_y", *pd.residual_time_correlation_y);
    return o;
}

QJsonObject correlationJson(const ParameterCorrelation &c)
{
    return QJsonObject{{"first", q(c.first)}, {"second", q(c.second)}, {"correlation", c.correlation}};
}

// The camera estimate inside the LSFE: every estimate with its standard error, the
// principal point's treatment and the correlation that decided it, the largest
// correlations and the condition number.
QJsonObject cameraJson(const CameraCalibration &c)
{
    QJsonArray parameters;
    for (const CalibrationParameter &p : c.parameters)
        parameters.append(QJsonObject{{"name", q(p.name)}, {"unit", q(p.unit)}, {"value", p.value},
                                      {"std_error", p.std_error}});
    QJsonArray largest;
    for (const ParameterCorrelation &r : c.largest_correlations)
        largest.append(correlationJson(r));
    return QJsonObject{{"principal_point_mode", principalPointModeName(c.principal_point_mode)},
                       {"principal_point_estimated", c.principal_point_estimated},
                       {"principal_point_px", QJsonArray{c.estimated.principal_point_px.x(),
                                                         c.estimated.principal_point_px.y()}},
                       {"principal_point_rotation_correlation", correlationJson(c.principal_point_rotation_correlation)},
                       {"parameters", parameters},
                       {"largest_correlations", largest},
                       {"condition_number", c.normal_matrix_condition_number},
                       {"rms_residual_before_px", c.rms_residual_before_px},
                       {"rms_residual_after_px", c.rms_residual_after_px},
                       {"iterations", c.iterations}};
}

// The ladder rung by rung; NaN (no NEA, no bound) is written as null.
QJsonObject sensitivityJson(const SensitivityResult &s)
{
    const auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    QJsonArray rungs;
    for (const SensitivityAtMagnitude &m : s.magnitudes)
        rungs.append(QJsonObject{{"magnitude", m.magnitude},
                                 {"trials", m.trials},
                                 {"detected", m.detected},
                                 {"saturated", m.saturated},
                                 {"detection_probability", m.detection_probability},
                                 {"wilson_interval", QJsonObject{{"lower", m.interval.lower},
                                                                 {"upper", m.interval.upper},
                                                                 {"level", m.interval.level}}},
                                 {"nea_x_px", number(m.nea_x_px)},
                                 {"nea_y_px", number(m.nea_y_px)},
                                 {"nea_x_arcsec", number(m.nea_x_arcsec)},
                                 {"nea_y_arcsec", number(m.nea_y_arcsec)},
                                 {"nea_degrees_of_freedom", m.nea_degrees_of_freedom},
                                 {"bound_x_px", number(m.bound_x_px)},
                                 {"bound_y_px", number(m.bound_y_px)},
                                 {"bound_electrons", number(m.electrons)}});
    QJsonObject o{{"positions", s.positions},
                  {"detection_probability", s.detection_probability},
                  {"limiting_magnitude", s.limiting_magnitude ? QJsonValue(*s.limiting_magnitude) : QJsonValue()},
                  {"limiting_note", q(s.limiting_note)},
                  {"reference_magnitude", number(s.reference_magnitude)},
                  {"reference_electrons", number(s.reference_electrons)},
                  {"magnitudes", rungs}};
    return o;
}

// The sweeps rate by rate and axis, the lag and the tracking; NaN is written as null.
QJsonObject rateJson(const RateResult &r)
{
    const auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    QJsonArray rates;
    for (const RateAtAxis &a : r.rates)
        rates.append(QJsonObject{{"rate_deg_s", a.rate_deg_s},
                                 {"axis", q(a.axis)},
                                 {"samples", a.samples},
                                 {"valid", a.valid},
                                 {"valid_share", a.valid_share},
                                 {"mean_x_arcsec", number(a.mean_x_arcsec)},
                                 {"mean_y_arcsec", number(a.mean_y_arcsec)},
                                 {"mean_lag_arcsec", number(a.mean_lag_arcsec)},
                                 {"noise_x_arcsec", number(a.noise_x_arcsec)},
                                 {"noise_y_arcsec", number(a.noise_y_arcsec)},
                                 {"noise_degrees_of_freedom", a.noise_degrees_of_freedom}});
    QJsonArray tracking;
    for (const RateTrackingLoss &t : r.tracking)
        tracking.append(QJsonObject{{"axis", q(t.axis)},
                                    {"rate_deg_s", t.rate_deg_s ? QJsonValue(*t.rate_deg_s) : QJsonValue()},
                                    {"note", q(t.note)}});
    return QJsonObject{{"lag_ms", number(r.lag_ms)},
                       {"lag_interval_ms", QJsonObject{{"lower", number(r.lag_interval_ms.lower)},
                                                       {"upper", number(r.lag_interval_ms.upper)},
                                                       {"level", r.lag_interval_ms.level}}},
                       {"lag_degrees_of_freedom", r.lag_degrees_of_freedom},
                       {"tracking_threshold", r.tracking_threshold},
                       {"tracking_loss_deg_s",
                        r.tracking_loss_deg_s ? QJsonValue(*r.tracking_loss_deg_s) : QJsonValue()},
                       {"tracking", tracking},
                       {"rates", rates}};
}

// Both fits and the hysteresis per axis, then the plateaus in the profile's order; NaN
// (no hysteresis without a setpoint on both legs) is written as null.
QJsonObject thermalJson(const ThermalResult &t)
{
    const auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    const auto interval = [&](const ConfidenceInterval &i) {
        return QJsonObject{{"lower", number(i.lower)}, {"upper", number(i.upper)}, {"level", i.level}};
    };
    const auto axis = [&](const ThermalAxis &a) {
        return QJsonObject{{"coefficient_arcsec_per_c", number(a.coefficient_arcsec_per_c)},
                           {"coefficient_interval", interval(a.coefficient_interval)},
                           {"linear_rms_arcsec", number(a.linear_rms_arcsec)},
                           {"quadratic_slope_arcsec_per_c", number(a.quadratic_slope_arcsec_per_c)},
                           {"quadratic_arcsec_per_c2", number(a.quadratic_arcsec_per_c2)},
                           {"quadratic_interval", interval(a.quadratic_interval)},
                           {"quadratic_rms_arcsec", number(a.quadratic_rms_arcsec)},
                           {"hysteresis_arcsec", number(a.hysteresis_arcsec)},
                           {"hysteresis_interval", interval(a.hysteresis_interval)}};
    };
    QJsonArray plateaus;
    for (const ThermalPlateau &p : t.plateaus)
        plateaus.append(QJsonObject{{"plateau", p.plateau},
                                    {"setpoint_c", p.setpoint_c},
                                    {"sensor_temperature_c", p.sensor_temperature_c},
                                    {"down_leg", p.down_leg},
                                    {"bias_x_arcsec", p.bias_x_arcsec},
                                    {"bias_y_arcsec", p.bias_y_arcsec}});
    return QJsonObject{{"x", axis(t.x)},
                       {"y", axis(t.y)},
                       {"positions", t.positions},
                       {"reference_temperature_c", t.reference_temperature_c},
                       {"hysteresis_pairs", t.hysteresis_pairs},
                       {"degrees_of_freedom", t.degrees_of_freedom},
                       {"plateaus", plateaus}};
}

// Which table position a part took at its steps (ReferenceUse).
QJsonObject referenceJson(const ReferenceUse &use)
{
    return QJsonObject{{"reference", tableReferenceName(use.option)},
                       {"capture_readback_steps", use.capture_readback_steps},
                       {"settled_readback_steps", use.settled_readback_steps},
                       {"commanded_steps", use.commanded_steps}};
}

QJsonObject details(const CampaignResult &r)
{
    QJsonObject d;
    QJsonObject references;
    for (const auto &[part, use] :
         {std::pair{"te_single", &r.te_reference}, std::pair{"te_static", &r.te_static_reference},
          std::pair{"hsfe", &r.hsfe_reference}, std::pair{"lsfe", &r.lsfe_reference}})
        if (*use)
            references.insert(part, referenceJson(**use));
    if (!references.isEmpty())
        d.insert("table_reference", references);
    if (r.te_single) {
        d.insert("te_single", QJsonObject{{"positions", r.te_single->position_count},
                                          {"min_samples_per_position", r.te_single->min_samples_per_position},
                                          {"mean_sigma_x_px", r.te_single->mean_sigma_x_px},
                                          {"mean_sigma_y_px", r.te_single->mean_sigma_y_px},
                                          {"degrees_of_freedom", r.te_single->degrees_of_freedom},
                                          {"between_position_sd_x_px", r.te_single->between_position_sd_x_px},
                                          {"between_position_sd_y_px", r.te_single->between_position_sd_y_px},
                                          {"interval_degrees_of_freedom_x",
                                           r.te_single->three_sigma_figures.x.degrees_of_freedom},
                                          {"interval_degrees_of_freedom_y",
                                           r.te_single->three_sigma_figures.y.degrees_of_freedom}});
    }
    if (r.te_static) {
        d.insert("te_static", QJsonObject{{"samples", r.te_static->sample_count},
                                          {"sample_rate_hz", r.te_static->sample_rate_hz},
                                          {"polynomial_order", r.te_static->polynomial_order},
                                          {"median_star_count", r.te_static_star_count},
                                          {"sigma_x_arcsec", r.te_static->x.sigma_arcsec},
                                          {"sigma_y_arcsec", r.te_static->y.sigma_arcsec},
                                          {"sigma_z_arcsec", r.te_static->z.sigma_arcsec}});
    }
    if (r.hsfe) {
        QJsonArray routes;
        for (const HsfeRouteAnalysis &route : r.hsfe->routes)
            routes.append(QJsonObject{{"axis", route.axis == RouteAxis::X ? "x" : "y"},
                                      {"steps", static_cast<int>(route.position_px.size())},
                                      {"rms_px", route.rms_px}});
        QJsonObject h{{"routes", routes}, {"trend_order", r.hsfe->trend_order}};
        if (r.hsfe->x) {
            h.insert("sigma_x_px", r.hsfe->x->sigma_px);
            h.insert("interval_degrees_of_freedom_x", r.hsfe->x->interval_degrees_of_freedom);
        }
        if (r.hsfe->y) {
            h.insert("sigma_y_px", r.hsfe->y->sigma_px);
            h.insert("interval_degrees_of_freedom_y", r.hsfe->y->interval_degrees_of_freedom);
        }
        d.insert("hsfe", h);
    }
    if (r.lsfe) {
        QJsonObject l{{"positions", r.lsfe->position_count},
                      {"samples_per_position", r.lsfe->samples_per_position},
                      {"delta_x_arcsec", r.lsfe->delta_x.inArcseconds()},
                      {"delta_y_arcsec", r.lsfe->delta_y.inArcseconds()},
                      {"surface_order", r.lsfe->surface_order},
                      {"surface_condition_number", r.lsfe->surface_condition_number},
                      {"camera_estimated", r.lsfe->camera_estimated},
                      {"sigma_x_arcsec", r.lsfe->x.sigma.inArcseconds()},
                      {"sigma_y_arcsec", r.lsfe->y.sigma.inArcseconds()},
                      {"t_x_arcsec", r.lsfe->x.t.inArcseconds()},
                      {"t_y_arcsec", r.lsfe->y.t.inArcseconds()}};
        // The intervals' equivalent dof and the surface values' kurtosis behind them.
        QJsonObject intervals;
        for (const auto &[name, c] : {std::pair<const char *, const LsfeComponent *>{"x", &r.lsfe->x},
                                      {"y", &r.lsfe->y},
                                      {"total", &r.lsfe->total}})
            intervals.insert(name, QJsonObject{{"lsfe_degrees_of_freedom", c->lsfe_degrees_of_freedom},
                                               {"sigma_degrees_of_freedom", c->sigma_degrees_of_freedom},
                                               {"t_degrees_of_freedom", c->t_degrees_of_freedom},
                                               {"surface_kurtosis", c->surface_kurtosis}});
        l.insert("intervals", intervals);
        if (r.lsfe->calibration)
            l.insert("camera", cameraJson(*r.lsfe->calibration));
        d.insert("lsfe", l);
    }
    if (r.sensitivity)
        d.insert("sensitivity", sensitivityJson(*r.sensitivity));
    if (r.rate)
        d.insert("rate", rateJson(*r.rate));
    if (r.thermal)
        d.insert("thermal", thermalJson(*r.thermal));
    if (!r.drift.empty()) {
        QJsonArray drift;
        for (const PartDrift &pd : r.drift)
            drift.append(driftJson(pd, r.pixel_angle_arcsec));
        d.insert("drift", drift);
    }
    if (r.budget) {
        d.insert("combination", QJsonObject{{"convention", combinationConventionName(r.options.combination_convention)},
                                            {"sigma_level", sigmaLevelName(quantityLevel("combined.x", r.options))},
                                            {"star_count", r.budget->star_count},
                                            {"roll_to_cross_axis_ratio", r.budget->geometry.roll_to_cross_axis_ratio},
                                            {"roll_rule_low_arcsec", r.budget->roll_rule_low.inArcseconds()},
                                            {"roll_rule_high_arcsec", r.budget->roll_rule_high.inArcseconds()},
                                            {"geometry_roll_within_rule", r.budget->geometry_roll_within_rule},
                                            {"star_layout", starLayoutJson(r.options.star_layout, r.budget->geometry)}});
    }
    return d;
}

[[noreturn]] void bad(const std::string &field, const std::string &why)
{
    throw std::invalid_argument("result: " + field + ": " + why);
}

QJsonValue member(const QJsonObject &o, const char *name, const std::string &path)
{
    if (!o.contains(name))
        bad(path + name, "missing");
    return o.value(name);
}

std::string str(const QJsonObject &o, const char *name, const std::string &path)
{
    const QJsonValue v = member(o, name, path);
    if (!v.isString())
        bad(path + name, "expected a string");
    return v.toString().toStdString();
}

double num(const QJsonObject &o, const char *name, const std::string &path)
{
    const QJsonValue v = member(o, name, path);
    if (!v.isDouble())
        bad(path + name, "expected a number");
    return v.toDouble();
}

SigmaLevel level(const QJsonObject &o, const std::string &path)
{
    try {
        return sigmaLevelFromName(str(o, "sigma_level", path));
    } catch (const std::invalid_argument &e) {
        bad(path + "sigma_level", e.what());
    }
}

// Versions 1 and 2 stored no level: TE and HSFE were 3 sigma, LSFE the 1-sigma statistic of
// formula 12, the biases means, and the combination always the paper's mixed sum; a check
// compared the figure's own value, at its level.
SigmaLevel legacyLevel(const std::string &quantity)
{
    if (quantity.rfind("lsfe.", 0) == 0)
        return SigmaLevel::One;
    if (quantity.rfind("bias.", 0) == 0)
        return SigmaLevel::Mean;
    if (quantity.rfind("combined.", 0) == 0 || quantity.rfind("n_star.", 0) == 0)
        return SigmaLevel::Mixed;
    return SigmaLevel::Three;
}

// A figure of a version-1 or -2 result under today's honest name: "bias total angle" was the
// mean error angle, the total-angle LSFE a magnitude, the geometry's roll a model whose
// interval measured nothing.
void renameLegacyFigure(ResultFigure &figure, int version)
{
    if (figure.quantity == "bias.total") {
        figure.quantity = "lsfe.mean_angle";
        figure.label = "mean error angle (magnitude)";
        figure.ecss_term = "none (magnitude of the error)";
        figure.magnitude = true;
    } else if (figure.quantity == "lsfe.total") {
        figure.magnitude = true;
    } else if (figure.quantity == "n_star.z") {
        figure.model_based = true;
        figure.model = "roll from a star layout that a version-" + std::to_string(version) + " result does not state";
        figure.has_interval = false;
    }
}

QJsonArray arr(const QJsonObject &o, const char *name, const std::string &path)
{
    const QJsonValue v = member(o, name, path);
    if (!v.isArray())
        bad(path + name, "expected an array");
    return v.toArray();
}

} // namespace

std::string campaignResultToJson(const CampaignResult &r, const std::string &software_version,
                                 const std::string &created_utc)
{
    QJsonArray figures;
    for (const ResultFigure &f : resultFigures(r))
        figures.append(figureJson(f));
    QJsonArray checks;
    for (const SpecificationCheck &c : r.checks) {
        QJsonObject check{{"quantity", q(c.quantity)},
                          {"ecss_term", q(c.ecss_term)},
                          {"value_arcsec", c.value_arcsec},
                          {"limit_arcsec", c.limit_arcsec},
                          {"sigma_level", sigmaLevelName(c.level)},
                          {"pass", c.pass}};
        if (std::string_view(c.unit) != "arcsec")
            check.insert("unit", QString::fromLatin1(c.unit));
        if (c.at_least)
            check.insert("at_least", true);
        checks.append(check);
    }
    QJsonArray notes;
    for (const std::string &n : r.notes)
        notes.append(q(n));
    QJsonArray completeness;
    for (const PartCompleteness &p : r.completeness)
        completeness.append(QJsonObject{{"part", q(p.part)},
                                        {"planned_steps", p.planned},
                                        {"done_steps", p.done},
                                        {"share", p.share()},
                                        {"complete", p.share() >= r.options.min_valid_share}});
    // The parts whose figures stand on too few valid steps, named at the top of the result.
    QJsonArray invalid_parts;
    for (const PartCompleteness &p : incompleteParts(r))
        invalid_parts.append(QJsonObject{{"part", q(p.part)},
                                         {"planned_steps", p.planned},
                                         {"done_steps", p.done},
                                         {"share", p.share()},
                                         {"min_valid_share", r.options.min_valid_share}});
    QJsonArray not_analysed;
    for (const PartFailure &f : r.not_analysed)
        not_analysed.append(QJsonObject{{"part", q(f.part)}, {"reason", q(f.reason)}});
    QJsonObject options;
    for (const auto &[name, value] : describeAnalysisOptions(r.options))
        options.insert(q(name), q(value));
    const QJsonObject root{{"schema", "starbench.result"},
                           {"version", kResultSchemaVersion},
                           {"software_version", q(software_version)},
                           {"created_utc", q(created_utc)},
                           {"procedure", q(r.procedure)},
                           {"pixel_angle_arcsec", r.pixel_angle_arcsec},
                           {"options", options},
                           {"figures", figures},
                           {"checks", checks},
                           {"notes", notes},
                           {"completeness", completeness},
                           {"not_analysed", not_analysed},
                           {"invalid_parts", invalid_parts},
                           {"complete", !resultIsIncomplete(r)},
                           {"details", details(r)}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

StoredResult storedResultFromJson(const std::string &json)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    if (error.error != QJsonParseError::NoError)
        bad("(document)", "not valid JSON: " + error.errorString().toStdString());
    if (!doc.isObject())
        bad("(document)", "expected an object");
    const QJsonObject root = doc.object();
    if (str(root, "schema", "") != "starbench.result")
        bad("schema", "expected \"starbench.result\"");
    const double version = num(root, "version", "");
    if (version != 1.0 && version != 2.0 && version != 3.0 && version != kResultSchemaVersion)
        bad("version", "only versions 1 to " + std::to_string(kResultSchemaVersion) + " are known");
    const bool has_levels = version >= 3.0;
    StoredResult out;
    out.procedure = str(root, "procedure", "");
    out.software_version = str(root, "software_version", "");
    out.created_utc = str(root, "created_utc", "");
    const QJsonValue options = member(root, "options", "");
    if (!options.isObject())
        bad("options", "expected an object");
    const QJsonObject option_values = options.toObject();
    for (auto it = option_values.begin(); it != option_values.end(); ++it)
        out.options.emplace_back(it.key().toStdString(), it.value().toString().toStdString());
    const QJsonArray figures = arr(root, "figures", "");
    for (qsizetype i = 0; i < figures.size(); ++i) {
        const std::string path = "figures[" + std::to_string(i) + "].";
        if (!figures[i].isObject())
            bad(path, "expected an object");
        const QJsonObject f = figures[i].toObject();
        ResultFigure figure;
        figure.quantity = str(f, "quantity", path);
        figure.label = str(f, "label", path);
        figure.ecss_term = str(f, "ecss_term", path);
        figure.value_arcsec = num(f, "value_arcsec", path);
        figure.level = has_levels ? level(f, path) : legacyLevel(figure.quantity);
        figure.magnitude = f.value("magnitude").toBool(false);
        figure.model_based = f.value("model_based").toBool(false);
        figure.at_least = f.value("at_least").toBool(false);
        // Results written before figures carried their unit: the one figure with a lower
        // limit was the limiting magnitude.
        figure.unit = storedUnit(f.value("unit").toString(), figure.at_least ? "mag" : "arcsec");
        if (figure.model_based)
            figure.model = str(f, "model", path);
        if (f.contains("interval_arcsec")) {
            const QJsonObject iv = f.value("interval_arcsec").toObject();
            figure.has_interval = true;
            figure.interval_arcsec = {num(iv, "lower", path + "interval_arcsec."),
                                      num(iv, "upper", path + "interval_arcsec."),
                                      num(iv, "level", path + "interval_arcsec.")};
        }
        if (!has_levels)
            renameLegacyFigure(figure, static_cast<int>(version));
        out.figures.push_back(std::move(figure));
    }
    const QJsonArray checks = arr(root, "checks", "");
    for (qsizetype i = 0; i < checks.size(); ++i) {
        const std::string path = "checks[" + std::to_string(i) + "].";
        const QJsonObject c = checks[i].toObject();
        const QJsonValue pass = member(c, "pass", path);
        if (!pass.isBool())
            bad(path + "pass", "expected true or false");
        std::string quantity = str(c, "quantity", path);
        if (!has_levels && quantity == "bias.total")
            quantity = "lsfe.mean_angle";
        out.checks.push_back({quantity, str(c, "ecss_term", path), num(c, "value_arcsec", path),
                              num(c, "limit_arcsec", path), pass.toBool(),
                              has_levels ? level(c, path) : legacyLevel(quantity)});
        if (c.value("at_least").toBool(false))
            out.checks.back().at_least = true;
        out.checks.back().unit = storedUnit(c.value("unit").toString(), out.checks.back().at_least ? "mag" : "arcsec");
    }
    for (const QJsonValue &n : arr(root, "notes", ""))
        out.notes.push_back(n.toString().toStdString());
    // Version 1 had no parts that failed: a part either ran whole or the analysis stopped.
    if (version >= 2.0) {
        const QJsonArray failures = arr(root, "not_analysed", "");
        for (qsizetype i = 0; i < failures.size(); ++i) {
            const std::string path = "not_analysed[" + std::to_string(i) + "].";
            if (!failures[i].isObject())
                bad(path, "expected an object");
            const QJsonObject f = failures[i].toObject();
            out.not_analysed.push_back({str(f, "part", path), str(f, "reason", path)});
        }
    }
    return out;
}

} // namespace starbench
