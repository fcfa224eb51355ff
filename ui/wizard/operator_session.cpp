#include "ui/wizard/operator_session.h"

#include "core/units/utc_time.h"

namespace starbench::ui {

QString OperatorSession::signInProblem(const QString &name, const QString &role) const
{
    if (name.trimmed().isEmpty())
        return tr("Give the operator's name.");
    if (name.trimmed() != name)
        return tr("The operator's name \"%1\" has spaces around it.").arg(name);
    if (name.contains(QLatin1Char('\n')) || name.contains(QLatin1Char('\r')))
        return tr("The operator's name is one line.");
    if (!roles_.contains(role))
        return tr("\"%1\" is not a role of this workstation (%2).").arg(role, roles_.join(QStringLiteral(", ")));
    return {};
}

QString OperatorSession::signIn(const QString &name, const QString &role)
{
    const QString problem = signInProblem(name, role);
    if (!problem.isEmpty())
        return problem;
    current_ = OperatorSignInRecord{name.toStdString(), role.toStdString(), utcNow()};
    emit changed();
    return {};
}

void OperatorSession::signOut()
{
    if (!current_)
        return;
    current_.reset();
    emit changed();
}

} // namespace starbench::ui
