#include "core/plan/plan.h"

#include "core/plan/acceptance_include.h"
#include "core/plan/json_array_split.h"
#include "core/plan/procedure_names.h"

#include "core/json/json_reader.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <algorithm>
#include <optional>
#include <stdexcept>

namespace starbench {
namespace {

constexpr const char *kSource = "plan";

using json::JsonObjectReader;
using Fields = JsonObjectReader;

// The object's members are read by name; a plan does not refuse members it does not know
// (a later version's additions are read by that version).
Procedure procedureOf(Fields &f, const char *key)
{
    return f.choice(key, kProcedureNames);
}

// Version 1 plans have no drift reference: reference_every and drift_reference are read
// from version 2 on, and are 0 and false before.
PlanParameters readParameters(Fields f, int version)
{
    PlanParameters p;
    p.procedure = procedureOf(f, "procedure");
    p.seed = f.unsignedInteger("seed", true);
    p.optimise_order = f.boolean("optimise_order");
    Fields ts = f.object("te_static");
    p.te_static = {ts.number("duration_s"), ts.number("rate_hz"), ts.number("chunk_s")};
    Fields te = f.object("te_single");
    p.te_single = {te.integer("positions"), te.integer("captures"), te.number("field_fraction")};
    Fields h = f.object("hsfe");
    p.hsfe = {h.number("step_pixel_fraction"), h.integer("steps_per_route"), h.integer("captures_per_step"),
              h.number("region_fraction"), version >= 2 ? h.integer("reference_every") : 0};
    Fields l = f.object("lsfe");
    p.lsfe = {l.integer("positions"), l.integer("captures"), l.number("region_fraction"), l.boolean("jittered_grid"),
              version >= 2 ? l.integer("reference_every") : 0};
    // Only an acceptance plan that includes procedures has the member: the others read as before.
    if (std::optional<Fields> a = f.optionalObject("acceptance")) {
        const json::JsonArrayReader include = a->array("include");
        std::vector<std::string> names;
        for (std::size_t i = 0; i < include.size(); ++i)
            names.push_back(include.string(i));
        p.acceptance_include = acceptanceIncludeFromNames(names, kSource);
    }
    const std::vector<Procedure> parts = partsOf(p);
    if (std::find(parts.begin(), parts.end(), Procedure::Sensitivity) != parts.end()) {
        Fields m = f.object("sensitivity");
        p.sensitivity = {m.number("magnitude_min"), m.number("magnitude_max"), m.number("magnitude_step"),
                         m.integer("positions"),    m.number("off_axis_fraction"), m.integer("captures")};
    }
    if (std::find(parts.begin(), parts.end(), Procedure::Rate) != parts.end()) {
        Fields r = f.object("rate");
        const json::JsonArrayReader rates = r.array("rates_deg_s");
        p.rate.rates_deg_s.clear();
        for (std::size_t k = 0; k < rates.size(); ++k) {
            if (!rates.at(k).isDouble())
                rates.fail(k, "a number", json::describeValue(rates.at(k)));
            p.rate.rates_deg_s.push_back(rates.at(k).toDouble());
        }
        const json::JsonArrayReader axes = r.array("axes");
        p.rate.axes.clear();
        for (std::size_t k = 0; k < axes.size(); ++k) {
            const std::string name = axes.string(k);
            const std::optional<RateAxis> axis = kRateAxisNames.find(name);
            if (!axis)
                axes.fail(k, kRateAxisNames.expected(), "\"" + name + "\"");
            p.rate.axes.push_back(*axis);
        }
        p.rate.samples = r.integer("samples");
        p.rate.field_fraction = r.number("field_fraction");
    }
    if (std::find(parts.begin(), parts.end(), Procedure::Thermal) != parts.end()) {
        Fields t = f.object("thermal");
        json::JsonArrayReader setpoints = t.array("setpoints_c");
        p.thermal.setpoints_c.clear();
        for (std::size_t i = 0; i < setpoints.size(); ++i) {
            const QJsonValue v = setpoints.at(i);
            if (!v.isDouble())
                setpoints.fail(i, "a temperature in degC", json::describeValue(v));
            p.thermal.setpoints_c.push_back(v.toDouble());
        }
        p.thermal.settle_rate_c_per_min = t.number("settle_rate_c_per_min");
        p.thermal.settle_hold_s = t.number("settle_hold_s");
        p.thermal.settle_interval_s = t.number("settle_interval_s");
        p.thermal.settle_timeout_s = t.number("settle_timeout_s");
        p.thermal.positions = t.integer("positions");
        p.thermal.off_axis_fraction = t.number("off_axis_fraction");
        p.thermal.captures = t.integer("captures");
    }
    return p;
}

PlanInstrument readInstrument(Fields f)
{
    PlanInstrument in;
    in.width_px = f.integer("width_px");
    in.height_px = f.integer("height_px");
    in.field_of_view_deg = f.number("field_of_view_deg");
    Fields lim = f.object("limits");
    in.limits = {lim.number("rotation_min_deg"), lim.number("rotation_max_deg"), lim.number("tilt_min_deg"),
                 lim.number("tilt_max_deg")};
    in.max_speed_deg_s = f.number("max_speed_deg_s");
    in.acceleration_deg_s2 = f.number("acceleration_deg_s2");
    in.settle_s = f.number("settle_s");
    in.exposure_ms = f.number("exposure_ms");
    in.attitude_rate_hz = f.number("attitude_rate_hz");
    return in;
}

PlanStep readStep(Fields f, int expected_index, const PlanParameters &parameters, int version)
{
    PlanStep s;
    s.index = f.integer("index");
    if (s.index != expected_index)
        f.fail("index", std::to_string(expected_index) + " (the steps in order)", std::to_string(s.index));
    s.part = procedureOf(f, "part");
    const std::vector<Procedure> parts = partsOf(parameters);
    if (std::find(parts.begin(), parts.end(), s.part) == parts.end())
        f.fail("part", "a part of a " + procedureName(parameters.procedure) + " plan",
               "\"" + procedureName(s.part) + "\"");
    s.kind = f.choice("kind", kStepKindNames);
    Fields target = f.object("target");
    s.target = {target.number("rotation_deg"), target.number("tilt_deg")};
    s.expected_x_px = f.number("expected_x_px");
    s.expected_y_px = f.number("expected_y_px");
    s.captures = f.integer("captures");
    s.route_id = f.integer("route_id");
    s.route_step = f.integer("route_step");
    s.drift_reference = version >= 2 && f.boolean("drift_reference");
    if (s.drift_reference && s.part != Procedure::Hsfe && s.part != Procedure::Lsfe)
        f.fail("drift_reference", "false (only hsfe and lsfe steps are drift references)", "true");
    if (s.part == Procedure::Sensitivity)
        s.star_magnitude = f.number("star_magnitude", json::Range::between(-5.0, 20.0, "mag"));
    else if (f.has("star_magnitude"))
        f.fail("star_magnitude", "absent (only sensitivity steps set the star's magnitude)", "a number");
    if (s.part == Procedure::Rate) {
        if (s.kind != StepKind::StarCaptures)
            f.fail("kind", "\"star-captures\" (a rate step is a sweep of star captures)",
                   "\"" + stepKindName(s.kind) + "\"");
        s.rate_deg_s = f.number("rate_deg_s", json::Range::above(0.0, "deg/s"));
        s.rate_axis = f.choice("rate_axis", kRateAxisNames);
        Fields end = f.object("sweep_end");
        s.sweep_end = {end.number("rotation_deg"), end.number("tilt_deg")};
    } else if (f.has("rate_deg_s")) {
        f.fail("rate_deg_s", "absent (only rate steps turn the table at a rate)", "a number");
    }
    if (s.part == Procedure::Thermal) {
        s.chamber_setpoint_c = f.number("chamber_setpoint_c", json::Range::between(-273.15, 1000.0, "degC"));
        s.plateau = f.integer("plateau", json::Range::between(0, 1'000'000));
    } else if (f.has("chamber_setpoint_c")) {
        f.fail("chamber_setpoint_c", "absent (only thermal steps set the chamber)", "a number");
    }
    return s;
}

VisitOrderSummary readOrdering(Fields f)
{
    VisitOrderSummary o;
    o.part = procedureOf(f, "part");
    o.generated_travel_deg = f.number("generated_travel_deg");
    o.ordered_travel_deg = f.number("ordered_travel_deg");
    o.generated_move_time_s = f.number("generated_move_time_s");
    o.ordered_move_time_s = f.number("ordered_move_time_s");
    return o;
}

// The document read in place, or nullopt when the text is not JSON.
std::optional<QJsonDocument> parsed(std::string_view text)
{
    QJsonParseError error{};
    QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray::fromRawData(text.data(), static_cast<qsizetype>(text.size())), &error);
    if (error.error != QJsonParseError::NoError)
        return std::nullopt;
    return doc;
}

// The steps parsed one at a time from their own text; nullopt when one of them is not
// JSON, so that the whole text's parse names the offset.
std::optional<std::vector<PlanStep>> readSplitSteps(const std::vector<std::string_view> &elements,
                                                    const PlanParameters &parameters, int version)
{
    std::vector<PlanStep> steps;
    steps.reserve(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        const std::optional<QJsonDocument> doc = parsed(elements[i]);
        if (!doc)
            return std::nullopt;
        const std::string path = json::indexPath("steps", i);
        if (!doc->isObject())
            throw json::JsonFieldError(kSource, path, "an object", doc->isArray() ? "an array" : "a single value");
        steps.push_back(readStep(Fields(doc->object(), kSource, path), static_cast<int>(i), parameters, version));
    }
    return steps;
}

} // namespace

Plan planFromJson(const std::string &json)
{
    // The steps are read one at a time from their own text, never as one document of the
    // whole plan; any text the split cannot delimit is parsed whole, as it always was.
    std::optional<SplitJsonArray> split = splitTopLevelArray(json, "steps");
    std::optional<Fields> root;
    if (split) {
        std::optional<QJsonDocument> rest = parsed(split->rest);
        if (rest && rest->isObject()) {
            json::refuseDuplicateKeys(json, kSource);
            root.emplace(rest->object(), kSource, "");
        } else {
            split.reset();  // the whole text's parse names the offset
        }
    }
    if (!root)
        root.emplace(json::parseJsonObject(json, kSource));
    if (const std::string schema = root->string("schema"); schema != "starbench.plan")
        root->fail("schema", "\"starbench.plan\"", "\"" + schema + "\"");
    const int version = root->integer("version");
    if (version < 1 || version > kPlanSchemaVersion)
        root->fail("version", "a version this build reads, 1 .. " + std::to_string(kPlanSchemaVersion),
                   std::to_string(version));

    Plan plan;
    plan.parameters = readParameters(root->object("parameters"), version);
    plan.instrument = readInstrument(root->object("instrument"));
    validatePlanInstrument(plan.instrument, kSource);
    validatePlanParameters(plan.parameters, plan.instrument, kSource);
    std::optional<std::vector<PlanStep>> steps;
    if (split) {
        (void)root->array("steps");  // the placeholder: the member is there and an array
        steps = readSplitSteps(split->elements, plan.parameters, version);
    }
    if (!steps) {
        // Unsplit, or a step that is not JSON: the whole text's parse names the offset.
        const json::JsonArrayReader array = json::parseJsonObject(json, kSource).array("steps");
        steps.emplace();
        for (std::size_t i = 0; i < array.size(); ++i)
            steps->push_back(readStep(array.object(i), static_cast<int>(i), plan.parameters, version));
    }
    plan.steps = std::move(*steps);
    const json::JsonArrayReader ordering = root->array("ordering");
    for (std::size_t i = 0; i < ordering.size(); ++i)
        plan.ordering.push_back(readOrdering(ordering.object(i)));
    return plan;
}

} // namespace starbench
