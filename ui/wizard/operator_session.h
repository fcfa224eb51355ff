#pragma once

#include "core/session/operator_sign_in.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace starbench::ui {

// Who works at the workstation now: signed in once per workstation session (File > Sign in,
// or when the first test opens) with a name and one of the roles of the settings, until
// File > Sign out. Every test then records that operator: the name in the session header,
// the role and the sign-in time as the session's "operator signed in" event
// (core/session/operator_sign_in.h), and the report's signature block shows both.
// Lives on the UI thread.
class OperatorSession : public QObject {
    Q_OBJECT
public:
    explicit OperatorSession(QObject *parent = nullptr) : QObject(parent) {}

    // The roles offered (WorkstationValues::operator_roles).
    void setRoles(const QStringList &roles) { roles_ = roles; }
    const QStringList &roles() const { return roles_; }

    // Empty when `name` and `role` may sign in, else why not: a name that is empty, has
    // spaces around it or a line break, or a role that the settings do not offer.
    QString signInProblem(const QString &name, const QString &role) const;
    // Signs in (replacing whoever was); returns signInProblem, signing in nobody when it is
    // not empty.
    QString signIn(const QString &name, const QString &role);
    void signOut();

    bool isSignedIn() const { return current_.has_value(); }
    // The signed-in operator; nothing when nobody is.
    const std::optional<OperatorSignInRecord> &current() const { return current_; }
    QString name() const { return current_ ? QString::fromStdString(current_->name) : QString(); }
    QString role() const { return current_ ? QString::fromStdString(current_->role) : QString(); }

signals:
    void changed();

private:
    QStringList roles_;
    std::optional<OperatorSignInRecord> current_;
};

} // namespace starbench::ui
