#pragma once

#include "core/plan/plan.h"

#include <QString>
#include <functional>
#include <optional>
#include <vector>

namespace starbench::ui {

enum class PlannerFieldKind { Integer, Real, Flag, Seed };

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
};

// Every field of PlanParameters but the procedure, grouped by part in the method's order.
const std::vector<PlannerField> &plannerFields();
const PlannerField *findPlannerField(const QString &key);

// A number as typed: a decimal, or a fraction "a/b" (a micro-step of "1/3" px).
std::optional<double> parseRealText(const QString &text);

} // namespace starbench::ui
