#include "ui/wizard/sign_in_dialog.h"

#include "ui/wizard/operator_session.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace starbench::ui {

SignInDialog::SignInDialog(OperatorSession &session, QWidget *parent) : QDialog(parent), session_(session)
{
    setObjectName(QStringLiteral("signInDialog"));
    setWindowTitle(tr("Sign in"));
    name_ = new QLineEdit(session.name(), this);
    name_->setObjectName(QStringLiteral("signInName"));
    role_ = new QComboBox(this);
    role_->setObjectName(QStringLiteral("signInRole"));
    role_->addItems(session.roles());
    if (session.isSignedIn())
        role_->setCurrentText(session.role());
    problem_ = new QLabel(this);
    problem_->setObjectName(QStringLiteral("signInProblem"));
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #b00000"));
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *form = new QFormLayout;
    form->addRow(tr("Operator:"), name_);
    form->addRow(tr("Role:"), role_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Every test until you sign out records you as its operator, and its report "
                                    "shows you in its signature block."),
                                 this));
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &SignInDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(name_, &QLineEdit::textChanged, this, &SignInDialog::revalidate);
    connect(role_, &QComboBox::currentTextChanged, this, &SignInDialog::revalidate);
    revalidate();
}

void SignInDialog::revalidate()
{
    const QString problem = session_.signInProblem(name_->text(), role_->currentText());
    problem_->setText(problem);
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

void SignInDialog::accept()
{
    const QString problem = session_.signIn(name_->text(), role_->currentText());
    problem_->setText(problem);
    if (problem.isEmpty())
        QDialog::accept();
}

} // namespace starbench::ui
