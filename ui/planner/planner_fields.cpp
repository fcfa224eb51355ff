#include "ui/planner/planner_fields.h"

#include "core/plan/parameter_lists.h"
#include "core/plan/procedure_names.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>
#include <cmath>
#include <limits>

namespace starbench::ui {
namespace {

QString trField(const char *text)
{
    return QCoreApplication::translate("PlannerFields", text);
}

} // namespace

QString PlannerField::label() const
{
    return trField(label_source);
}

QString PlannerChoice::label() const
{
    return trField(label_source);
}

QString choicesText(const PlannerField &field, const QStringList &chosen)
{
    QStringList names;
    for (const PlannerChoice &choice : field.choices)
        if (chosen.contains(choice.name))
            names << choice.name;
    return names.join(QStringLiteral(", "));
}

QStringList chosenNames(const QString &text)
{
    QStringList names;
    for (const QString &entry : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        if (!entry.trimmed().isEmpty())
            names << entry.trimmed();
    return names;
}

namespace {

template <typename T> using Member = T &(*)(PlanParameters &);

// Reads through an accessor on a copy: PlanParameters is a few plain fields.
template <typename T> T readMember(Member<T> member, PlanParameters parameters)
{
    return member(parameters);
}

template <typename T> void copyMember(Member<T> member, const PlanParameters &from, PlanParameters &to)
{
    member(to) = readMember(member, from);
}

PlannerField integerField(const char *key, const char *label, Procedure part, Member<int> member)
{
    PlannerField f{QString::fromLatin1(key), label, part, PlannerFieldKind::Integer, {}, {}, {}, {}};
    f.parse = [member](PlanParameters &p, const QString &text) {
        bool ok = false;
        const qlonglong value = text.trimmed().toLongLong(&ok);
        if (!ok)
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "not a whole number: \"%1\"")).arg(text);
        if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "too large: %1")).arg(text);
        member(p) = static_cast<int>(value);
        return QString();
    };
    f.format = [member](const PlanParameters &p) { return QString::number(readMember(member, p)); };
    f.copy = [member](const PlanParameters &from, PlanParameters &to) { copyMember(member, from, to); };
    return f;
}

PlannerField realField(const char *key, const char *label, Procedure part, Member<double> member)
{
    PlannerField f{QString::fromLatin1(key), label, part, PlannerFieldKind::Real, {}, {}, {}, {}};
    f.parse = [member](PlanParameters &p, const QString &text) {
        const std::optional<double> value = parseRealText(text);
        if (!value)
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "not a number: \"%1\"")).arg(text);
        member(p) = *value;
        return QString();
    };
    // The shortest text that reads back as the same double: a default of 1/3.5 survives.
    f.format = [member](const PlanParameters &p) {
        return QString::number(readMember(member, p), 'g', QLocale::FloatingPointShortest);
    };
    f.copy = [member](const PlanParameters &from, PlanParameters &to) { copyMember(member, from, to); };
    return f;
}

PlannerField flagField(const char *key, const char *label, std::optional<Procedure> part, Member<bool> member)
{
    PlannerField f{QString::fromLatin1(key), label, part, PlannerFieldKind::Flag, {}, {}, {}, {}};
    f.parse = [member](PlanParameters &p, const QString &text) {
        const QString t = text.trimmed().toLower();
        if (t != QLatin1String("true") && t != QLatin1String("false"))
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "expected true or false, got \"%1\"")).arg(text);
        member(p) = t == QLatin1String("true");
        return QString();
    };
    f.format = [member](const PlanParameters &p) {
        return readMember(member, p) ? QStringLiteral("true") : QStringLiteral("false");
    };
    f.copy = [member](const PlanParameters &from, PlanParameters &to) { copyMember(member, from, to); };
    return f;
}

// The reason a list entry is refused, in the language installed now.
QString entryReason(const ListEntryError &e, const QString &expected)
{
    return trField(QT_TRANSLATE_NOOP("PlannerFields", "entry %1 of %2, \"%3\", is not %4"))
        .arg(e.entry())
        .arg(e.count())
        .arg(QString::fromStdString(e.text()), expected);
}

// A list of numbers as typed, "20, 30, 40, 30, 20", read as `--param` reads it (core/plan's
// parseNumberList); the limits of its entries are core/plan's validation's.
PlannerField numberListField(const char *key, const char *label, Procedure part, Member<std::vector<double>> member)
{
    PlannerField f{QString::fromLatin1(key), label, part, PlannerFieldKind::Real, {}, {}, {}, {}};
    const std::string name = key;
    f.parse = [member, name](PlanParameters &p, const QString &text) {
        try {
            member(p) = parseNumberList(text.toStdString(), name);
        } catch (const ListEntryError &e) {
            return entryReason(e, trField(QT_TRANSLATE_NOOP("PlannerFields", "a number")));
        }
        return QString();
    };
    f.format = [member](const PlanParameters &p) {
        return QString::fromStdString(numberListText(readMember(member, p), ", "));
    };
    f.copy = [member](const PlanParameters &from, PlanParameters &to) { copyMember(member, from, to); };
    return f;
}

// The axes the rate sweeps turn, one check box each, at least one.
PlannerField rateAxesField()
{
    PlannerField f{QStringLiteral("rate.axes"), QT_TRANSLATE_NOOP("PlannerFields", "Axes"), Procedure::Rate,
                   PlannerFieldKind::Choices, {}, {}, {}, {}};
    f.choices = {
        {QString::fromStdString(rateAxisName(RateAxis::Azimuth)), QT_TRANSLATE_NOOP("PlannerFields", "azimuth")},
        {QString::fromStdString(rateAxisName(RateAxis::Tilt)), QT_TRANSLATE_NOOP("PlannerFields", "tilt")},
        {QString::fromStdString(rateAxisName(RateAxis::Both)), QT_TRANSLATE_NOOP("PlannerFields", "both at once")},
    };
    f.parse = [](PlanParameters &p, const QString &text) {
        if (text.trimmed().isEmpty())
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "choose at least one axis"));
        try {
            p.rate.axes = parseRateAxisList(text.toStdString(), "rate.axes");
        } catch (const ListEntryError &e) {
            return entryReason(e, trField(QT_TRANSLATE_NOOP("PlannerFields", "one of %1"))
                                      .arg(QString::fromStdString(kRateAxisNames.known())));
        }
        return QString();
    };
    f.format = [](const PlanParameters &p) { return QString::fromStdString(rateAxisListText(p.rate.axes, ", ")); };
    f.copy = [](const PlanParameters &from, PlanParameters &to) { to.rate.axes = from.rate.axes; };
    return f;
}

PlannerField seedField()
{
    PlannerField f{QStringLiteral("seed"), QT_TRANSLATE_NOOP("PlannerFields", "Seed"), std::nullopt, PlannerFieldKind::Seed, {}, {}, {}, {}};
    f.parse = [](PlanParameters &p, const QString &text) {
        bool ok = false;
        const qulonglong value = text.trimmed().toULongLong(&ok);
        if (!ok)
            return trField(QT_TRANSLATE_NOOP("PlannerFields", "not a non-negative whole number: \"%1\"")).arg(text);
        p.seed = value;
        return QString();
    };
    f.format = [](const PlanParameters &p) { return QString::number(p.seed); };
    f.copy = [](const PlanParameters &from, PlanParameters &to) { to.seed = from.seed; };
    return f;
}

std::vector<PlannerField> makeFields()
{
    using P = PlanParameters;
    return {
        seedField(),
        flagField("optimise_order", QT_TRANSLATE_NOOP("PlannerFields", "Short-travel visit order"), std::nullopt, [](P &p) -> bool & { return p.optimise_order; }),
        realField("te_static.duration_s", QT_TRANSLATE_NOOP("PlannerFields", "Duration (s)"), Procedure::TeStatic, [](P &p) -> double & { return p.te_static.duration_s; }),
        realField("te_static.rate_hz", QT_TRANSLATE_NOOP("PlannerFields", "Attitude rate (Hz)"), Procedure::TeStatic, [](P &p) -> double & { return p.te_static.rate_hz; }),
        realField("te_static.chunk_s", QT_TRANSLATE_NOOP("PlannerFields", "Chunk per step (s)"), Procedure::TeStatic, [](P &p) -> double & { return p.te_static.chunk_s; }),
        integerField("te_single.positions", QT_TRANSLATE_NOOP("PlannerFields", "Positions N"), Procedure::TeSingle, [](P &p) -> int & { return p.te_single.positions; }),
        integerField("te_single.captures", QT_TRANSLATE_NOOP("PlannerFields", "Captures per position K"), Procedure::TeSingle, [](P &p) -> int & { return p.te_single.captures; }),
        realField("te_single.field_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Field fraction"), Procedure::TeSingle, [](P &p) -> double & { return p.te_single.field_fraction; }),
        realField("hsfe.step_pixel_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Micro-step (px)"), Procedure::Hsfe, [](P &p) -> double & { return p.hsfe.step_pixel_fraction; }),
        integerField("hsfe.steps_per_route", QT_TRANSLATE_NOOP("PlannerFields", "Steps per route"), Procedure::Hsfe, [](P &p) -> int & { return p.hsfe.steps_per_route; }),
        integerField("hsfe.captures_per_step", QT_TRANSLATE_NOOP("PlannerFields", "Captures per step"), Procedure::Hsfe, [](P &p) -> int & { return p.hsfe.captures_per_step; }),
        realField("hsfe.region_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Region fraction"), Procedure::Hsfe, [](P &p) -> double & { return p.hsfe.region_fraction; }),
        integerField("hsfe.reference_every", QT_TRANSLATE_NOOP("PlannerFields", "Drift reference every (steps, 0 = none)"), Procedure::Hsfe, [](P &p) -> int & { return p.hsfe.reference_every; }),
        integerField("lsfe.positions", QT_TRANSLATE_NOOP("PlannerFields", "Points N"), Procedure::Lsfe, [](P &p) -> int & { return p.lsfe.positions; }),
        integerField("lsfe.captures", QT_TRANSLATE_NOOP("PlannerFields", "Captures per point M"), Procedure::Lsfe, [](P &p) -> int & { return p.lsfe.captures; }),
        realField("lsfe.region_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Region fraction"), Procedure::Lsfe, [](P &p) -> double & { return p.lsfe.region_fraction; }),
        flagField("lsfe.jittered_grid", QT_TRANSLATE_NOOP("PlannerFields", "Jittered grid"), Procedure::Lsfe, [](P &p) -> bool & { return p.lsfe.jittered_grid; }),
        integerField("lsfe.reference_every", QT_TRANSLATE_NOOP("PlannerFields", "Drift reference every (points, 0 = none)"), Procedure::Lsfe, [](P &p) -> int & { return p.lsfe.reference_every; }),
        realField("sensitivity.magnitude_min", QT_TRANSLATE_NOOP("PlannerFields", "Brightest magnitude"), Procedure::Sensitivity, [](P &p) -> double & { return p.sensitivity.magnitude_min; }),
        realField("sensitivity.magnitude_max", QT_TRANSLATE_NOOP("PlannerFields", "Faintest magnitude"), Procedure::Sensitivity, [](P &p) -> double & { return p.sensitivity.magnitude_max; }),
        realField("sensitivity.magnitude_step", QT_TRANSLATE_NOOP("PlannerFields", "Magnitude step"), Procedure::Sensitivity, [](P &p) -> double & { return p.sensitivity.magnitude_step; }),
        integerField("sensitivity.positions", QT_TRANSLATE_NOOP("PlannerFields", "Field positions"), Procedure::Sensitivity, [](P &p) -> int & { return p.sensitivity.positions; }),
        realField("sensitivity.off_axis_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Off-axis radius (fraction of the half-width)"), Procedure::Sensitivity, [](P &p) -> double & { return p.sensitivity.off_axis_fraction; }),
        integerField("sensitivity.captures", QT_TRANSLATE_NOOP("PlannerFields", "Captures per magnitude K"), Procedure::Sensitivity, [](P &p) -> int & { return p.sensitivity.captures; }),
        numberListField("rate.rates_deg_s", QT_TRANSLATE_NOOP("PlannerFields", "Rates (°/s, in order)"), Procedure::Rate, [](P &p) -> std::vector<double> & { return p.rate.rates_deg_s; }),
        rateAxesField(),
        integerField("rate.samples", QT_TRANSLATE_NOOP("PlannerFields", "Samples per rate and axis"), Procedure::Rate, [](P &p) -> int & { return p.rate.samples; }),
        realField("rate.field_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Field fraction the sweeps cross"), Procedure::Rate, [](P &p) -> double & { return p.rate.field_fraction; }),
        numberListField("thermal.setpoints_c", QT_TRANSLATE_NOOP("PlannerFields", "Setpoints (°C, in order)"), Procedure::Thermal, [](P &p) -> std::vector<double> & { return p.thermal.setpoints_c; }),
        realField("thermal.settle_rate_c_per_min", QT_TRANSLATE_NOOP("PlannerFields", "Settled below (°C/min)"), Procedure::Thermal, [](P &p) -> double & { return p.thermal.settle_rate_c_per_min; }),
        realField("thermal.settle_hold_s", QT_TRANSLATE_NOOP("PlannerFields", "Settled for (s)"), Procedure::Thermal, [](P &p) -> double & { return p.thermal.settle_hold_s; }),
        realField("thermal.settle_interval_s", QT_TRANSLATE_NOOP("PlannerFields", "Temperature sampled every (s)"), Procedure::Thermal, [](P &p) -> double & { return p.thermal.settle_interval_s; }),
        realField("thermal.settle_timeout_s", QT_TRANSLATE_NOOP("PlannerFields", "Settle timeout (s)"), Procedure::Thermal, [](P &p) -> double & { return p.thermal.settle_timeout_s; }),
        integerField("thermal.positions", QT_TRANSLATE_NOOP("PlannerFields", "Field positions"), Procedure::Thermal, [](P &p) -> int & { return p.thermal.positions; }),
        realField("thermal.off_axis_fraction", QT_TRANSLATE_NOOP("PlannerFields", "Off-axis radius (fraction of the half-width)"), Procedure::Thermal, [](P &p) -> double & { return p.thermal.off_axis_fraction; }),
        integerField("thermal.captures", QT_TRANSLATE_NOOP("PlannerFields", "Captures per position K"), Procedure::Thermal, [](P &p) -> int & { return p.thermal.captures; }),
    };
}

} // namespace

const std::vector<PlannerField> &plannerFields()
{
    static const std::vector<PlannerField> fields = makeFields();
    return fields;
}

const PlannerField *findPlannerField(const QString &key)
{
    for (const PlannerField &field : plannerFields())
        if (field.key == key)
            return &field;
    return nullptr;
}

std::optional<double> parseRealText(const QString &text)
{
    const QString t = text.trimmed();
    const qsizetype slash = t.indexOf(QLatin1Char('/'));
    bool ok = false;
    double value = 0.0;
    if (slash < 0) {
        value = t.toDouble(&ok);
    } else {
        bool ok_den = false;
        const double numerator = t.left(slash).trimmed().toDouble(&ok);
        const double denominator = t.mid(slash + 1).trimmed().toDouble(&ok_den);
        ok = ok && ok_den && denominator != 0.0;
        value = ok ? numerator / denominator : 0.0;
    }
    if (!ok || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace starbench::ui
