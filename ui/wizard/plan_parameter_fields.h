#pragma once

#include "core/plan/plan.h"

#include <QCoreApplication>
#include <QString>
#include <functional>
#include <vector>

namespace starbench::ui {

// One editable plan parameter, by the dotted name `--param` uses ("te_single.positions").
struct PlanParameterField {
    enum class Kind { Integer, Real, Flag };
    QString name;
    QString label;
    Kind kind = Kind::Integer;
    std::function<QString(const PlanParameters &)> text;
    // Throws std::invalid_argument naming the field when `text` is not of its kind.
    std::function<void(PlanParameters &, const QString &)> apply;
};

class PlanParameterFields {
    Q_DECLARE_TR_FUNCTIONS(PlanParameterFields)
public:
    // The seed, the order optimisation and the parameters of every part of `procedure`.
    static std::vector<PlanParameterField> forProcedure(Procedure procedure);
};

} // namespace starbench::ui
