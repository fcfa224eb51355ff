#pragma once

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace starbench::ui {

class OperatorSession;

// File > Sign in, and the question before the first test: the operator's name and one of
// the workstation's roles. OK signs in (OperatorSession::signIn) and stays disabled, with
// the reason shown, while the name is refused. Children: "signInName", "signInRole",
// "signInProblem".
class SignInDialog : public QDialog {
    Q_OBJECT
public:
    explicit SignInDialog(OperatorSession &session, QWidget *parent = nullptr);

public slots:
    void accept() override;

private:
    void revalidate();

    OperatorSession &session_;
    QLineEdit *name_;
    QComboBox *role_;
    QLabel *problem_;
    QDialogButtonBox *buttons_;
};

} // namespace starbench::ui
