#include "ui/wizard/plan_parameter_fields.h"

#include <QLocale>
#include <algorithm>
#include <stdexcept>

namespace starbench::ui {
namespace {

using Field = PlanParameterField;

std::invalid_argument notA(const QString &name, const char *what, const QString &text)
{
    return std::invalid_argument(QStringLiteral("%1 must be %2, got \"%3\"").arg(name, QLatin1String(what), text).toStdString());
}

template <typename Member>
Field intField(const QString &name, const QString &label, Member member)
{
    return {name, label, Field::Kind::Integer,
            [member](const PlanParameters &p) {
                PlanParameters copy = p;  // the accessor hands out a reference
                return QString::number(member(copy));
            },
            [name, member](PlanParameters &p, const QString &text) {
                bool ok = false;
                const int value = text.trimmed().toInt(&ok);
                if (!ok)
                    throw notA(name, "a whole number", text);
                member(p) = value;
            }};
}

template <typename Member>
Field realField(const QString &name, const QString &label, Member member)
{
    return {name, label, Field::Kind::Real,
            [member](const PlanParameters &p) {
                PlanParameters copy = p;
                return QString::number(member(copy), 'g', QLocale::FloatingPointShortest);
            },
            [name, member](PlanParameters &p, const QString &text) {
                bool ok = false;
                const double value = text.trimmed().toDouble(&ok);
                if (!ok)
                    throw notA(name, "a number", text);
                member(p) = value;
            }};
}

template <typename Member>
Field flagField(const QString &name, const QString &label, Member member)
{
    return {name, label, Field::Kind::Flag,
            [member](const PlanParameters &p) {
                PlanParameters copy = p;
                return member(copy) ? QStringLiteral("true") : QStringLiteral("false");
            },
            [name, member](PlanParameters &p, const QString &text) {
                if (text == QLatin1String("true"))
                    member(p) = true;
                else if (text == QLatin1String("false"))
                    member(p) = false;
                else
                    throw notA(name, "true or false", text);
            }};
}

} // namespace

std::vector<PlanParameterField> PlanParameterFields::forProcedure(Procedure procedure)
{
    std::vector<Field> fields;
    fields.push_back({QStringLiteral("seed"), tr("Seed"), Field::Kind::Integer,
                      [](const PlanParameters &p) { return QString::number(p.seed); },
                      [](PlanParameters &p, const QString &text) {
                          bool ok = false;
                          const qulonglong value = text.trimmed().toULongLong(&ok);
                          if (!ok)
                              throw notA(QStringLiteral("seed"), "a non-negative whole number", text);
                          p.seed = value;
                      }});
    const std::vector<Procedure> parts = partsOf(procedure);
    const auto has = [&](Procedure part) { return std::find(parts.begin(), parts.end(), part) != parts.end(); };
    if (has(Procedure::TeSingle) || has(Procedure::Lsfe))
        fields.push_back(flagField(QStringLiteral("optimise_order"), tr("Short-travel visit order"),
                                   [](PlanParameters &p) -> bool & { return p.optimise_order; }));
    if (has(Procedure::TeStatic)) {
        fields.push_back(realField(QStringLiteral("te_static.duration_s"), tr("Static TE: duration (s)"),
                                   [](PlanParameters &p) -> double & { return p.te_static.duration_s; }));
        fields.push_back(realField(QStringLiteral("te_static.rate_hz"), tr("Static TE: attitude rate (Hz)"),
                                   [](PlanParameters &p) -> double & { return p.te_static.rate_hz; }));
        fields.push_back(realField(QStringLiteral("te_static.chunk_s"), tr("Static TE: step length (s)"),
                                   [](PlanParameters &p) -> double & { return p.te_static.chunk_s; }));
    }
    if (has(Procedure::TeSingle)) {
        fields.push_back(intField(QStringLiteral("te_single.positions"), tr("Single-star TE: positions N"),
                                  [](PlanParameters &p) -> int & { return p.te_single.positions; }));
        fields.push_back(intField(QStringLiteral("te_single.captures"), tr("Single-star TE: captures K per position"),
                                  [](PlanParameters &p) -> int & { return p.te_single.captures; }));
        fields.push_back(realField(QStringLiteral("te_single.field_fraction"), tr("Single-star TE: field fraction"),
                                   [](PlanParameters &p) -> double & { return p.te_single.field_fraction; }));
    }
    if (has(Procedure::Hsfe)) {
        fields.push_back(realField(QStringLiteral("hsfe.step_pixel_fraction"), tr("HSFE: micro-step (pixel fraction)"),
                                   [](PlanParameters &p) -> double & { return p.hsfe.step_pixel_fraction; }));
        fields.push_back(intField(QStringLiteral("hsfe.steps_per_route"), tr("HSFE: steps per route"),
                                  [](PlanParameters &p) -> int & { return p.hsfe.steps_per_route; }));
        fields.push_back(intField(QStringLiteral("hsfe.captures_per_step"), tr("HSFE: captures per step"),
                                  [](PlanParameters &p) -> int & { return p.hsfe.captures_per_step; }));
        fields.push_back(realField(QStringLiteral("hsfe.region_fraction"), tr("HSFE: region fraction"),
                                   [](PlanParameters &p) -> double & { return p.hsfe.region_fraction; }));
    }
    if (has(Procedure::Lsfe)) {
        fields.push_back(intField(QStringLiteral("lsfe.positions"), tr("LSFE: positions N"),
                                  [](PlanParameters &p) -> int & { return p.lsfe.positions; }));
        fields.push_back(intField(QStringLiteral("lsfe.captures"), tr("LSFE: captures M per position"),
                                  [](PlanParameters &p) -> int & { return p.lsfe.captures; }));
        fields.push_back(realField(QStringLiteral("lsfe.region_fraction"), tr("LSFE: region fraction"),
                                   [](PlanParameters &p) -> double & { return p.lsfe.region_fraction; }));
        fields.push_back(flagField(QStringLiteral("lsfe.jittered_grid"), tr("LSFE: jittered grid"),
                                   [](PlanParameters &p) -> bool & { return p.lsfe.jittered_grid; }));
    }
    return fields;
}

} // namespace starbench::ui
