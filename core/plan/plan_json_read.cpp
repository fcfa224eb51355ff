#include "core/plan/plan.h"

#include "core/plan/json_array_split.h"

#include "hal/files/json_duplicate_keys.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace starbench {
namespace {

[[noreturn]] void fail(const std::string &field, const std::string &what)
{
    throw std::invalid_argument("plan: " + field + ": " + what);
}

// Reads the members of one JSON object; `path` ("steps[3].target") names them in errors.
class Fields {
public:
    Fields(QJsonObject object, std::string path) : object_(std::move(object)), path_(std::move(path)) {}

    std::string field(const char *key) const { return path_.empty() ? key : path_ + "." + key; }

    QJsonValue value(const char *key) const
    {
        const auto it = object_.constFind(QLatin1String(key));
        if (it == object_.constEnd())
            fail(field(key), "missing");
        return *it;
    }
    double number(const char *key) const
    {
        const QJsonValue v = value(key);
        if (!v.isDouble())
            fail(field(key), "expected a number");
        return v.toDouble();
    }
    int integer(const char *key) const
    {
        const QJsonValue v = value(key);
        const double d = v.toDouble();
        if (!v.isDouble() || d != std::floor(d) || d < std::numeric_limits<int>::min()
            || d > std::numeric_limits<int>::max())
            fail(field(key), "expected an integer");
        return static_cast<int>(d);
    }
    bool boolean(const char *key) const
    {
        const QJsonValue v = value(key);
        if (!v.isBool())
            fail(field(key), "expected true or false");
        return v.toBool();
    }
    std::string string(const char *key) const
    {
        const QJsonValue v = value(key);
        if (!v.isString())
            fail(field(key), "expected a string");
        return v.toString().toStdString();
    }
    Fields object(const char *key) const
    {
        const QJsonValue v = value(key);
        if (!v.isObject())
            fail(field(key), "expected an object");
        return {v.toObject(), field(key)};
    }
    QJsonArray array(const char *key) const
    {
        const QJsonValue v = value(key);
        if (!v.isArray())
            fail(field(key), "expected an array");
        return v.toArray();
    }
    Procedure procedure(const char *key) const
    {
        const std::string name = string(key);
        const auto procedure = procedureFromName(name);
        if (!procedure)
            fail(field(key), "unknown procedure '" + name + "'");
        return *procedure;
    }
    // A decimal string (any 64-bit value) or a whole number up to 2^53.
    std::uint64_t seed(const char *key) const
    {
        const QJsonValue v = value(key);
        if (v.isDouble()) {
            const double d = v.toDouble();
            if (d < 0.0 || d != std::floor(d) || d > 9007199254740992.0)
                fail(field(key), "expected a non-negative integer");
            return static_cast<std::uint64_t>(d);
        }
        bool ok = false;
        const qulonglong s = v.isString() ? v.toString().toULongLong(&ok, 10) : 0;
        if (!ok)
            fail(field(key), "expected a non-negative integer or a string of digits");
        return static_cast<std::uint64_t>(s);
    }

private:
    QJsonObject object_;
    std::string path_;
};

Fields element(const QJsonArray &array, qsizetype i, const std::string &array_field)
{
    const std::string path = array_field + "[" + std::to_string(i) + "]";
    if (!array.at(i).isObject())
        fail(path, "expected an object");
    return {array.at(i).toObject(), path};
}

// Version 1 plans have no drift reference: reference_every and drift_reference are read
// from version 2 on, and are 0 and false before.
PlanParameters readParameters(const Fields &f, int version)
{
    PlanParameters p;
    p.procedure = f.procedure("procedure");
    p.seed = f.seed("seed");
    p.optimise_order = f.boolean("optimise_order");
    const Fields ts = f.object("te_static");
    p.te_static = {ts.number("duration_s"), ts.number("rate_hz"), ts.number("chunk_s")};
    const Fields te = f.object("te_single");
    p.te_single = {te.integer("positions"), te.integer("captures"), te.number("field_fraction")};
    const Fields h = f.object("hsfe");
    p.hsfe = {h.number("step_pixel_fraction"), h.integer("steps_per_route"), h.integer("captures_per_step"),
              h.number("region_fraction"), version >= 2 ? h.integer("reference_every") : 0};
    const Fields l = f.object("lsfe");
    p.lsfe = {l.integer("positions"), l.integer("captures"), l.number("region_fraction"), l.boolean("jittered_grid"),
              version >= 2 ? l.integer("reference_every") : 0};
    return p;
}

PlanInstrument readInstrument(const Fields &f)
{
    PlanInstrument in;
    in.width_px = f.integer("width_px");
    in.height_px = f.integer("height_px");
    in.field_of_view_deg = f.number("field_of_view_deg");
    const Fields lim = f.object("limits");
    in.limits = {lim.number("rotation_min_deg"), lim.number("rotation_max_deg"), lim.number("tilt_min_deg"),
                 lim.number("tilt_max_deg")};
    in.max_speed_deg_s = f.number("max_speed_deg_s");
    in.acceleration_deg_s2 = f.number("acceleration_deg_s2");
    in.settle_s = f.number("settle_s");
    in.exposure_ms = f.number("exposure_ms");
    in.attitude_rate_hz = f.number("attitude_rate_hz");
    return in;
}

PlanStep readStep(const Fields &f, int expected_index, Procedure procedure, int version)
{
    PlanStep s;
    s.index = f.integer("index");
    if (s.index != expected_index)
        fail(f.field("index"), "expected " + std::to_string(expected_index) + ", got " + std::to_string(s.index)
                                   + " (steps out of order)");
    s.part = f.procedure("part");
    const std::vector<Procedure> parts = partsOf(procedure);
    if (std::find(parts.begin(), parts.end(), s.part) == parts.end())
        fail(f.field("part"), "'" + procedureName(s.part) + "' is not a part of a " + procedureName(procedure) + " plan");
    const std::string kind = f.string("kind");
    const auto parsed = stepKindFromName(kind);
    if (!parsed)
        fail(f.field("kind"), "unknown step kind '" + kind + "'");
    s.kind = *parsed;
    const Fields target = f.object("target");
    s.target = {target.number("rotation_deg"), target.number("tilt_deg")};
    s.expected_x_px = f.number("expected_x_px");
    s.expected_y_px = f.number("expected_y_px");
    s.captures = f.integer("captures");
    s.route_id = f.integer("route_id");
    s.route_step = f.integer("route_step");
    s.drift_reference = version >= 2 && f.boolean("drift_reference");
    if (s.drift_reference && s.part != Procedure::Hsfe && s.part != Procedure::Lsfe)
        fail(f.field("drift_reference"), "only hsfe and lsfe steps are drift references");
    return s;
}

VisitOrderSummary readOrdering(const Fields &f)
{
    VisitOrderSummary o;
    o.part = f.procedure("part");
    o.generated_travel_deg = f.number("generated_travel_deg");
    o.ordered_travel_deg = f.number("ordered_travel_deg");
    o.generated_move_time_s = f.number("generated_move_time_s");
    o.ordered_move_time_s = f.number("ordered_move_time_s");
    return o;
}

// The document read in place, or nullopt (with `error` set) when the text is not JSON.
std::optional<QJsonDocument> parsed(std::string_view text, QJsonParseError &error)
{
    QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray::fromRawData(text.data(), static_cast<qsizetype>(text.size())), &error);
    if (error.error != QJsonParseError::NoError)
        return std::nullopt;
    return doc;
}

QJsonDocument parseJson(std::string_view text)
{
    QJsonParseError error{};
    std::optional<QJsonDocument> doc = parsed(text, error);
    if (!doc)
        throw std::invalid_argument("plan: malformed JSON at offset " + std::to_string(error.offset) + ": "
                                    + error.errorString().toStdString());
    return std::move(*doc);
}

// The steps parsed one at a time from their own text; nullopt when one of them is not
// JSON, so that the whole text's parse names the offset.
std::optional<std::vector<PlanStep>> readSplitSteps(const std::vector<std::string_view> &elements,
                                                    Procedure procedure, int version)
{
    std::vector<PlanStep> steps;
    steps.reserve(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        QJsonParseError error{};
        const std::optional<QJsonDocument> doc = parsed(elements[i], error);
        if (!doc)
            return std::nullopt;
        const std::string path = "steps[" + std::to_string(i) + "]";
        if (!doc->isObject())
            fail(path, "expected an object");
        steps.push_back(readStep(Fields(doc->object(), path), static_cast<int>(i), procedure, version));
    }
    return steps;
}

} // namespace

Plan planFromJson(const std::string &json)
{
    // The steps are read one at a time from their own text, never as one document of the
    // whole plan; any text the split cannot delimit is parsed whole, as it always was.
    std::optional<SplitJsonArray> split = splitTopLevelArray(json, "steps");
    QJsonDocument doc;
    if (split) {
        QJsonParseError error{};
        if (std::optional<QJsonDocument> rest = parsed(split->rest, error))
            doc = std::move(*rest);
        else
            split.reset();  // the whole text's parse names the offset
    }
    if (!split)
        doc = parseJson(json);
    if (!doc.isObject())
        throw std::invalid_argument("plan: expected a JSON object at the top level");
    files::rejectDuplicateJsonKeys(json, "plan");
    const Fields root(doc.object(), "");
    if (const std::string schema = root.string("schema"); schema != "starbench.plan")
        fail("schema", "expected \"starbench.plan\", got \"" + schema + "\"");
    const int version = root.integer("version");
    if (version < 1 || version > kPlanSchemaVersion)
        fail("version", "unsupported version " + std::to_string(version) + " (this build reads versions 1 to "
                            + std::to_string(kPlanSchemaVersion) + ")");

    Plan plan;
    plan.parameters = readParameters(root.object("parameters"), version);
    plan.instrument = readInstrument(root.object("instrument"));
    try {
        validatePlanInstrument(plan.instrument);
        validatePlanParameters(plan.parameters, plan.instrument);
    } catch (const std::invalid_argument &e) {
        const std::string what = e.what();
        throw std::invalid_argument("plan: " + (what.rfind("instrument.", 0) == 0 ? what : "parameters." + what));
    }
    std::optional<std::vector<PlanStep>> steps;
    if (split) {
        (void)root.array("steps");  // the placeholder: the member is there and an array
        steps = readSplitSteps(split->elements, plan.parameters.procedure, version);
    }
    if (!steps) {
        // Unsplit, or a step that is not JSON: the whole text's parse names the offset.
        const QJsonArray array = Fields(parseJson(json).object(), "").array("steps");
        steps.emplace();
        for (qsizetype i = 0; i < array.size(); ++i)
            steps->push_back(
                readStep(element(array, i, "steps"), static_cast<int>(i), plan.parameters.procedure, version));
    }
    plan.steps = std::move(*steps);
    const QJsonArray ordering = root.array("ordering");
    for (qsizetype i = 0; i < ordering.size(); ++i)
        plan.ordering.push_back(readOrdering(element(ordering, i, "ordering")));
    return plan;
}

} // namespace starbench
