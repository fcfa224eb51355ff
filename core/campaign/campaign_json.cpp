#include "core/campaign/campaign_json.h"

#include "core/campaign/analysis_options.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <stdexcept>

namespace starbench {
namespace {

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
                                          {"degrees_of_freedom", r.te_single->degrees_of_freedom}});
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
        if (r.hsfe->x)
            h.insert("sigma_x_px", r.hsfe->x->sigma_px);
        if (r.hsfe->y)
            h.insert("sigma_y_px", r.hsfe->y->sigma_px);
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
        d.insert("lsfe", l);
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
    for (const SpecificationCheck &c : r.checks)
        checks.append(QJsonObject{{"quantity", q(c.quantity)},
                                  {"ecss_term", q(c.ecss_term)},
                                  {"value_arcsec", c.value_arcsec},
                                  {"limit_arcsec", c.limit_arcsec},
                                  {"sigma_level", sigmaLevelName(c.level)},
                                  {"pass", c.pass}});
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
    if (version != 1.0 && version != 2.0 && version != kResultSchemaVersion)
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
