#include "core/plan/plan.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <algorithm>
#include <stdexcept>

namespace starbench {
namespace {

QString name(Procedure procedure)
{
    return QString::fromStdString(procedureName(procedure));
}

QJsonObject positionJson(const hal::TurntablePosition &p)
{
    return {{"rotation_deg", p.rotation_deg}, {"tilt_deg", p.tilt_deg}};
}

QJsonObject parametersJson(const PlanParameters &p)
{
    QJsonObject o;
    o["procedure"] = name(p.procedure);
    // A string: JSON numbers are doubles and lose 64-bit seeds above 2^53.
    o["seed"] = QString::number(static_cast<qulonglong>(p.seed));
    o["optimise_order"] = p.optimise_order;
    o["te_static"] = QJsonObject{
        {"duration_s", p.te_static.duration_s}, {"rate_hz", p.te_static.rate_hz}, {"chunk_s", p.te_static.chunk_s}};
    o["te_single"] = QJsonObject{{"positions", p.te_single.positions},
                                 {"captures", p.te_single.captures},
                                 {"field_fraction", p.te_single.field_fraction}};
    o["hsfe"] = QJsonObject{{"step_pixel_fraction", p.hsfe.step_pixel_fraction},
                            {"steps_per_route", p.hsfe.steps_per_route},
                            {"captures_per_step", p.hsfe.captures_per_step},
                            {"region_fraction", p.hsfe.region_fraction},
                            {"reference_every", p.hsfe.reference_every}};
    o["lsfe"] = QJsonObject{{"positions", p.lsfe.positions},
                            {"captures", p.lsfe.captures},
                            {"region_fraction", p.lsfe.region_fraction},
                            {"jittered_grid", p.lsfe.jittered_grid},
                            {"reference_every", p.lsfe.reference_every}};
    // Only a plan with the ladder carries its parameters: the other plans read as before.
    if (!p.acceptance_include.empty()) {
        QJsonArray include;
        for (Procedure procedure : p.acceptance_include)
            include.append(name(procedure));
        o["acceptance"] = QJsonObject{{"include", include}};
    }
    const std::vector<Procedure> parts = partsOf(p);
    if (std::find(parts.begin(), parts.end(), Procedure::Sensitivity) != parts.end())
        o["sensitivity"] = QJsonObject{{"magnitude_min", p.sensitivity.magnitude_min},
                                       {"magnitude_max", p.sensitivity.magnitude_max},
                                       {"magnitude_step", p.sensitivity.magnitude_step},
                                       {"positions", p.sensitivity.positions},
                                       {"off_axis_fraction", p.sensitivity.off_axis_fraction},
                                       {"captures", p.sensitivity.captures}};
    if (std::find(parts.begin(), parts.end(), Procedure::Rate) != parts.end()) {
        QJsonArray rates;
        for (double r : p.rate.rates_deg_s)
            rates.append(r);
        QJsonArray axes;
        for (RateAxis a : p.rate.axes)
            axes.append(QString::fromStdString(rateAxisName(a)));
        o["rate"] = QJsonObject{{"rates_deg_s", rates},
                                {"axes", axes},
                                {"samples", p.rate.samples},
                                {"field_fraction", p.rate.field_fraction}};
    }
    if (std::find(parts.begin(), parts.end(), Procedure::Thermal) != parts.end()) {
        QJsonArray setpoints;
        for (double setpoint_c : p.thermal.setpoints_c)
            setpoints.append(setpoint_c);
        o["thermal"] = QJsonObject{{"setpoints_c", setpoints},
                                   {"settle_rate_c_per_min", p.thermal.settle_rate_c_per_min},
                                   {"settle_hold_s", p.thermal.settle_hold_s},
                                   {"settle_interval_s", p.thermal.settle_interval_s},
                                   {"settle_timeout_s", p.thermal.settle_timeout_s},
                                   {"positions", p.thermal.positions},
                                   {"off_axis_fraction", p.thermal.off_axis_fraction},
                                   {"captures", p.thermal.captures}};
    }
    return o;
}

QJsonObject instrumentJson(const PlanInstrument &in)
{
    return {{"width_px", in.width_px},
            {"height_px", in.height_px},
            {"field_of_view_deg", in.field_of_view_deg},
            {"limits", QJsonObject{{"rotation_min_deg", in.limits.rotation_min_deg},
                                   {"rotation_max_deg", in.limits.rotation_max_deg},
                                   {"tilt_min_deg", in.limits.tilt_min_deg},
                                   {"tilt_max_deg", in.limits.tilt_max_deg}}},
            {"max_speed_deg_s", in.max_speed_deg_s},
            {"acceleration_deg_s2", in.acceleration_deg_s2},
            {"settle_s", in.settle_s},
            {"exposure_ms", in.exposure_ms},
            {"attitude_rate_hz", in.attitude_rate_hz}};
}

QJsonObject stepJson(const PlanStep &s)
{
    QJsonObject o{{"index", s.index},
            {"part", name(s.part)},
            {"kind", QString::fromStdString(stepKindName(s.kind))},
            {"target", positionJson(s.target)},
            {"expected_x_px", s.expected_x_px},
            {"expected_y_px", s.expected_y_px},
            {"captures", s.captures},
            {"route_id", s.route_id},
            {"route_step", s.route_step},
            {"drift_reference", s.drift_reference}};
    if (s.hasStarMagnitude())
        o["star_magnitude"] = s.star_magnitude;
    if (s.hasRate()) {
        o["rate_deg_s"] = s.rate_deg_s;
        o["rate_axis"] = QString::fromStdString(rateAxisName(s.rate_axis));
        o["sweep_end"] = positionJson(s.sweep_end);
    }
    if (s.hasChamberSetpoint()) {
        o["chamber_setpoint_c"] = s.chamber_setpoint_c;
        o["plateau"] = s.plateau;
    }
    return o;
}

QJsonObject orderingJson(const VisitOrderSummary &o)
{
    return {{"part", name(o.part)},
            {"generated_travel_deg", o.generated_travel_deg},
            {"ordered_travel_deg", o.ordered_travel_deg},
            {"generated_move_time_s", o.generated_move_time_s},
            {"ordered_move_time_s", o.ordered_move_time_s}};
}

std::string text(const QJsonObject &root)
{
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

// One step in Qt's indented form at the depth of the steps array's elements (two levels):
// the plan is written element by element, never as one document of 200 000 steps (Qt
// holds about 230 MB for the 86 MB text), and reads exactly as that document would print.
void appendStep(std::string &out, const PlanStep &step)
{
    const QByteArray alone = QJsonDocument(stepJson(step)).toJson(QJsonDocument::Indented);
    qsizetype begin = 0;
    while (begin < alone.size()) {
        qsizetype end = alone.indexOf('\n', begin);
        if (end < 0)
            end = alone.size();
        if (end > begin) {
            if (begin > 0)
                out += '\n';
            out.append("        ").append(alone.constData() + begin, static_cast<std::size_t>(end - begin));
        }
        begin = end + 1;
    }
}

} // namespace

std::string planToJson(const Plan &plan)
{
    QJsonArray ordering;
    for (const auto &o : plan.ordering)
        ordering.append(orderingJson(o));
    QJsonObject root;
    root["schema"] = "starbench.plan";
    root["version"] = kPlanSchemaVersion;
    root["parameters"] = parametersJson(plan.parameters);
    root["instrument"] = instrumentJson(plan.instrument);
    root["ordering"] = ordering;
    if (plan.steps.empty()) {
        root["steps"] = QJsonArray();
        return text(root);
    }
    root["steps"] = QJsonArray{0};  // a placeholder element, replaced by the steps below
    const std::string rest = text(root);
    const std::string placeholder = "\"steps\": [\n        0\n    ]";
    const std::size_t at = rest.find(placeholder);
    if (at == std::string::npos)
        throw std::logic_error("planToJson: the steps placeholder is not where Qt's indented form puts it");
    std::string out;
    out.reserve(rest.size() + plan.steps.size() * 480);
    out.append(rest, 0, at).append("\"steps\": [");
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        out += i == 0 ? "\n" : ",\n";
        appendStep(out, plan.steps[i]);
    }
    out.append("\n    ]");
    out.append(rest, at + placeholder.size(), std::string::npos);
    return out;
}

std::string dryRunToJson(const DryRunReport &report)
{
    QJsonArray problems;
    for (const auto &p : report.problems)
        problems.append(QJsonObject{{"step_index", p.step_index}, {"message", QString::fromStdString(p.message)}});
    QJsonArray warnings;
    for (const auto &w : report.warnings)
        warnings.append(QString::fromStdString(w));
    QJsonArray parts;
    for (const auto &p : report.parts)
        parts.append(QJsonObject{{"part", name(p.part)},
                                 {"steps", p.steps},
                                 {"captures", static_cast<qint64>(p.captures)},
                                 {"duration_s", p.duration_s},
                                 {"source", QString::fromStdString(p.source)}});
    QJsonObject root;
    root["schema"] = "starbench.dry-run";
    root["version"] = 1;
    root["ok"] = report.ok;
    root["problems"] = problems;
    root["warnings"] = warnings;
    root["parts"] = parts;
    root["estimated_duration_s"] = report.estimated_duration_s;
    root["travel_deg"] = report.travel_deg;
    root["captures"] = static_cast<qint64>(report.captures);
    return text(root);
}

} // namespace starbench
