#pragma once

#include "core/plan/plan.h"

#include <QString>
#include <QStringList>
#include <functional>
#include <optional>
#include <vector>

namespace starbench::ui {

// Choices: a set of names (rate.axes), typed as a comma-separated list, shown as one check
// box per choice.
enum class PlannerFieldKind { Integer, Real, Flag, Seed, Choices };

// One choice of a Choices field: its name in the text, and its label.
struct PlannerChoice {
    QString name;
    const char *label_source = "";  // English; label() is it in the language installed now
    QString label() const;
};

// One editable plan parameter: its key (the CLI's --param name, "te_single.positions"),
// the part that uses it (none: every procedure), and how its text is read into and
// written from PlanParameters.
struct PlannerField {
    QString key;
    const char *label_source = "";  // English; label() is it in the language installed now
    QString label() const;
    std::optional<Procedure> part;
    PlannerFieldKind kind = PlannerFieldKind::Real;
    // Reads `text` into `parameters`; returns the reason when it is not a value of the
    // field's type (range checks are core/plan's), leaving `parameters` unchanged.
    std::function<QString(PlanParameters &parameters, const QString &text)> parse;
    std::function<QString(const PlanParameters &parameters)> format;
    std::function<void(const PlanParameters &from, PlanParameters &to)> copy;
    std::vector<PlannerChoice> choices;  // a Choices field's, in the order its text lists them
};

// Every field of PlanParameters but the procedure, grouped by part in the method's order.
const std::vector<PlannerField> &plannerFields();
const PlannerField *findPlannerField(const QString &key);

// A Choices field's text for the names chosen, listed in the field's order ("azimuth, both"),
// and the names a text chooses (blanks trimmed, empty entries dropped).
QString choicesText(const PlannerField &field, const QStringList &chosen);
QStringList chosenNames(const QString &text);

// A number as typed: a decimal, or a fraction "a/b" (a micro-step of "1/3" px).
std::optional<double> parseRealText(const QString &text);

} // namespace starbench::ui
