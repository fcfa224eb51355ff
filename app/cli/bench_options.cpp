#include "app/cli/bench_options.h"

#include "core/plan/acceptance_include.h"
#include "core/plan/parameter_lists.h"
#include "core/plan/procedure_names.h"

#include <QStringList>
#include <functional>
#include <optional>
#include <stdexcept>

namespace starbench::app {
namespace {

struct ParameterSlot {
    const char *name;
    std::function<void(PlanParameters &, const QString &value, const QString &name)> set;
    std::function<QString(const PlanParameters &)> get;
};

double toDouble(const QString &value, const QString &name)
{
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok)
        throw std::invalid_argument("plan parameter " + name.toStdString() + ": \"" + value.toStdString()
                                    + "\" is not a number");
    return v;
}

int toInt(const QString &value, const QString &name)
{
    bool ok = false;
    const int v = value.toInt(&ok);
    if (!ok)
        throw std::invalid_argument("plan parameter " + name.toStdString() + ": \"" + value.toStdString()
                                    + "\" is not an integer");
    return v;
}

// "20,30,40,30,20", "0.1,1,5": core/plan's list reader, as the planner's.
std::vector<double> toDoubles(const QString &value, const QString &name)
{
    return parseNumberList(value.toStdString(), name.toStdString());
}

bool toBool(const QString &value, const QString &name)
{
    if (value == QLatin1String("true") || value == QLatin1String("1"))
        return true;
    if (value == QLatin1String("false") || value == QLatin1String("0"))
        return false;
    throw std::invalid_argument("plan parameter " + name.toStdString() + ": \"" + value.toStdString()
                                + "\" is not true or false");
}

std::vector<RateAxis> toRateAxes(const QString &value, const QString &name)
{
    return parseRateAxisList(value.toStdString(), name.toStdString());
}

QString joined(const std::vector<double> &values)
{
    return QString::fromStdString(numberListText(values));
}

QString joined(const std::vector<RateAxis> &axes)
{
    return QString::fromStdString(rateAxisListText(axes));
}

#define STARBENCH_DOUBLE(n, field)                                                                  \
    {n, [](PlanParameters &p, const QString &v, const QString &k) { p.field = toDouble(v, k); },    \
     [](const PlanParameters &p) { return QString::number(p.field); }}
#define STARBENCH_INT(n, field)                                                                     \
    {n, [](PlanParameters &p, const QString &v, const QString &k) { p.field = toInt(v, k); },       \
     [](const PlanParameters &p) { return QString::number(p.field); }}
#define STARBENCH_BOOL(n, field)                                                                    \
    {n, [](PlanParameters &p, const QString &v, const QString &k) { p.field = toBool(v, k); },      \
     [](const PlanParameters &p) { return QString::fromLatin1(p.field ? "true" : "false"); }}

const std::vector<ParameterSlot> &parameterSlots()
{
    static const std::vector<ParameterSlot> table{
        STARBENCH_DOUBLE("te_static.duration_s", te_static.duration_s),
        STARBENCH_DOUBLE("te_static.rate_hz", te_static.rate_hz),
        STARBENCH_DOUBLE("te_static.chunk_s", te_static.chunk_s),
        STARBENCH_INT("te_single.positions", te_single.positions),
        STARBENCH_INT("te_single.captures", te_single.captures),
        STARBENCH_DOUBLE("te_single.field_fraction", te_single.field_fraction),
        STARBENCH_DOUBLE("hsfe.step_pixel_fraction", hsfe.step_pixel_fraction),
        STARBENCH_INT("hsfe.steps_per_route", hsfe.steps_per_route),
        STARBENCH_INT("hsfe.captures_per_step", hsfe.captures_per_step),
        STARBENCH_DOUBLE("hsfe.region_fraction", hsfe.region_fraction),
        STARBENCH_INT("hsfe.reference_every", hsfe.reference_every),
        STARBENCH_INT("lsfe.positions", lsfe.positions),
        STARBENCH_INT("lsfe.captures", lsfe.captures),
        STARBENCH_DOUBLE("lsfe.region_fraction", lsfe.region_fraction),
        STARBENCH_BOOL("lsfe.jittered_grid", lsfe.jittered_grid),
        STARBENCH_INT("lsfe.reference_every", lsfe.reference_every),
        STARBENCH_DOUBLE("sensitivity.magnitude_min", sensitivity.magnitude_min),
        STARBENCH_DOUBLE("sensitivity.magnitude_max", sensitivity.magnitude_max),
        STARBENCH_DOUBLE("sensitivity.magnitude_step", sensitivity.magnitude_step),
        STARBENCH_INT("sensitivity.positions", sensitivity.positions),
        STARBENCH_DOUBLE("sensitivity.off_axis_fraction", sensitivity.off_axis_fraction),
        STARBENCH_INT("sensitivity.captures", sensitivity.captures),
        // A comma-separated list, empty for none: "acceptance.include=sensitivity".
        {"acceptance.include",
         [](PlanParameters &p, const QString &v, const QString &) {
             p.acceptance_include = parseAcceptanceIncludeList(v.toStdString());
         },
         [](const PlanParameters &p) { return QString::fromStdString(acceptanceIncludeListText(p.acceptance_include)); }},
        {"rate.rates_deg_s", [](PlanParameters &p, const QString &v, const QString &k) { p.rate.rates_deg_s = toDoubles(v, k); },
         [](const PlanParameters &p) { return joined(p.rate.rates_deg_s); }},
        {"rate.axes", [](PlanParameters &p, const QString &v, const QString &k) { p.rate.axes = toRateAxes(v, k); },
         [](const PlanParameters &p) { return joined(p.rate.axes); }},
        STARBENCH_INT("rate.samples", rate.samples),
        STARBENCH_DOUBLE("rate.field_fraction", rate.field_fraction),
        {"thermal.setpoints_c", [](PlanParameters &p, const QString &v, const QString &k) { p.thermal.setpoints_c = toDoubles(v, k); },
         [](const PlanParameters &p) { return joined(p.thermal.setpoints_c); }},
        STARBENCH_DOUBLE("thermal.settle_rate_c_per_min", thermal.settle_rate_c_per_min),
        STARBENCH_DOUBLE("thermal.settle_hold_s", thermal.settle_hold_s),
        STARBENCH_DOUBLE("thermal.settle_interval_s", thermal.settle_interval_s),
        STARBENCH_DOUBLE("thermal.settle_timeout_s", thermal.settle_timeout_s),
        STARBENCH_INT("thermal.positions", thermal.positions),
        STARBENCH_DOUBLE("thermal.off_axis_fraction", thermal.off_axis_fraction),
        STARBENCH_INT("thermal.captures", thermal.captures),
        STARBENCH_BOOL("optimise_order", optimise_order),
    };
    return table;
}

#undef STARBENCH_DOUBLE
#undef STARBENCH_INT
#undef STARBENCH_BOOL

} // namespace

void applyPlanParameter(PlanParameters &parameters, const QString &assignment)
{
    const qsizetype eq = assignment.indexOf(QLatin1Char('='));
    if (eq <= 0)
        throw std::invalid_argument("--param \"" + assignment.toStdString() + "\": expected name=value");
    const QString name = assignment.left(eq);
    const QString value = assignment.mid(eq + 1);
    for (const ParameterSlot &slot : parameterSlots()) {
        if (name == QLatin1String(slot.name)) {
            slot.set(parameters, value, name);
            return;
        }
    }
    throw std::invalid_argument("unknown plan parameter \"" + name.toStdString()
                                + "\" (`starbench plan --list-params` lists them)");
}

QStringList describePlanParameters(const PlanParameters &parameters)
{
    QStringList lines;
    for (const ParameterSlot &slot : parameterSlots())
        lines << QStringLiteral("%1 = %2").arg(QLatin1String(slot.name), slot.get(parameters));
    return lines;
}

BenchChoice BenchOptions::benchChoice(const QCommandLineParser &parser) const
{
    BenchChoice choice;
    choice.kind = parser.value(bench).toStdString();
    choice.profile = parser.value(profile).toStdString();
    choice.profile_explicit = parser.isSet(profile);
    for (const QString &assignment : parser.values(set))
        choice.overrides.push_back(assignment.toStdString());
    if (parser.isSet(seed)) {
        bool ok = false;
        choice.seed = parser.value(seed).toULongLong(&ok);
        if (!ok)
            throw std::invalid_argument("--seed must be a non-negative integer, got \"" + parser.value(seed).toStdString()
                                        + "\"");
    }
    return choice;
}

PlanParameters BenchOptions::planParameters(const QCommandLineParser &parser, Procedure procedure) const
{
    PlanParameters parameters;
    parameters.procedure = procedure;
    if (parser.isSet(seed))
        parameters.seed = parser.value(seed).toULongLong();
    for (const QString &assignment : parser.values(param))
        applyPlanParameter(parameters, assignment);
    return parameters;
}

} // namespace starbench::app
