#include "ui/planner/planner_model.h"

#include "core/json/json_error.h"
#include "core/plan/acceptance_include.h"

#include <algorithm>
#include <stdexcept>

namespace starbench::ui {
namespace {
// The planner field a refusal names: its path less the "parameters." a plan file adds and
// less the entry of a list ("rate.rates_deg_s[2]": the message names the entry).
QString fieldNamedIn(const json::JsonFieldError &error)
{
    QString path = QString::fromStdString(error.path());
    const QString prefix = QStringLiteral("parameters.");
    if (path.startsWith(prefix))
        path = path.mid(prefix.size());
    if (path.endsWith(QLatin1Char(']')) && path.contains(QLatin1Char('[')))
        path.truncate(path.lastIndexOf(QLatin1Char('[')));
    return path;
}
} // namespace

PlannerModel::PlannerModel(const PlanInstrument &instrument, QObject *parent) : QObject(parent), instrument_(instrument)
{
    validatePlanInstrument(instrument_);
    for (const PlannerField &field : plannerFields())
        texts_[field.key] = field.format(good_);
    revalidate();
}

void PlannerModel::setInstrument(const PlanInstrument &instrument)
{
    validatePlanInstrument(instrument);
    instrument_ = instrument;
    revalidate();
    emit changed();
}

void PlannerModel::setProcedure(Procedure procedure)
{
    if (procedure == procedure_)
        return;
    procedure_ = procedure;
    revalidate();
    emit changed();
}

bool PlannerModel::setText(const QString &key, const QString &text)
{
    if (!findPlannerField(key))
        throw std::invalid_argument("planner: no parameter named \"" + key.toStdString() + "\"");
    if (texts_.value(key) != text) {
        texts_[key] = text;
        revalidate();
        emit changed();
    }
    return errors_.value(key).isEmpty();
}

QString PlannerModel::text(const QString &key) const
{
    return texts_.value(key);
}

QString PlannerModel::error(const QString &key) const
{
    return errors_.value(key);
}

bool PlannerModel::isUsed(const QString &key) const
{
    const PlannerField *field = findPlannerField(key);
    if (!field)
        return false;
    if (!field->part)
        return true;
    PlanParameters chosen;
    chosen.procedure = procedure_;
    chosen.acceptance_include = included_;
    const std::vector<Procedure> parts = partsOf(chosen);
    return std::find(parts.begin(), parts.end(), *field->part) != parts.end();
}

QStringList PlannerModel::errors() const
{
    QStringList out;
    for (const PlannerField &field : plannerFields())
        if (isUsed(field.key) && !errors_.value(field.key).isEmpty())
            out << field.key + QStringLiteral(": ") + errors_.value(field.key);
    if (!plan_error_.isEmpty())
        out << plan_error_;
    return out;
}

std::optional<PlanParameters> PlannerModel::validParameters() const
{
    if (!errors().isEmpty())
        return std::nullopt;
    PlanParameters parameters = good_;
    parameters.procedure = procedure_;
    parameters.acceptance_include = procedure_ == Procedure::Acceptance ? included_ : std::vector<Procedure>{};
    return parameters;
}

bool PlannerModel::isIncluded(Procedure procedure) const
{
    return std::find(included_.begin(), included_.end(), procedure) != included_.end();
}

void PlannerModel::setIncluded(Procedure procedure, bool included)
{
    if (!isAcceptanceIncludable(procedure))
        throw std::invalid_argument("planner: acceptance cannot include " + procedureName(procedure));
    if (included == isIncluded(procedure))
        return;
    std::vector<Procedure> next;
    for (Procedure p : kAcceptanceIncludable)
        if (p == procedure ? included : isIncluded(p))
            next.push_back(p);
    included_ = std::move(next);
    revalidate();
    emit changed();
}

void PlannerModel::setParameters(const PlanParameters &parameters)
{
    procedure_ = parameters.procedure;
    included_ = parameters.acceptance_include;
    for (const PlannerField &field : plannerFields())
        texts_[field.key] = field.format(parameters);
    revalidate();
    emit changed();
}

void PlannerModel::revalidate()
{
    errors_.clear();
    plan_error_.clear();
    PlanParameters candidate = good_;
    for (const PlannerField &field : plannerFields()) {
        const QString reason = field.parse(candidate, texts_.value(field.key));
        if (!reason.isEmpty())
            errors_[field.key] = reason;
    }
    // Every part is checked (acceptance, including all it can include, uses them all). Each
    // refusal names one field: mark it, put its last valid value back and check again, so
    // every bad field gets its reason.
    candidate.procedure = Procedure::Acceptance;
    candidate.acceptance_include.assign(kAcceptanceIncludable.begin(), kAcceptanceIncludable.end());
    for (std::size_t attempt = 0; attempt <= plannerFields().size(); ++attempt) {
        try {
            validatePlanParameters(candidate, instrument_);
            break;
        } catch (const json::JsonFieldError &e) {
            const QString message = QString::fromUtf8(e.what());
            const QString key = fieldNamedIn(e);
            const PlannerField *field = findPlannerField(key);
            if (!field || errors_.contains(key)) {
                plan_error_ = message;
                break;
            }
            errors_[key] = message;
            field->copy(good_, candidate);
        }
    }
    if (plan_error_.isEmpty())
        good_ = candidate;
    good_.procedure = procedure_;
    good_.acceptance_include.clear();
}

} // namespace starbench::ui
