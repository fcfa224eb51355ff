#pragma once

#include <QWizardPage>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;
class QTimer;

namespace starbench::ui {

class LiveViewWidget;
class ProcedureRunWorkflow;

// 1. Every device answers and none is faulted; Next stays disabled until it is so.
class BenchCheckPage : public QWizardPage {
    Q_OBJECT
public:
    explicit BenchCheckPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    void initializePage() override;
    bool isComplete() const override;

private:
    void showResult();

    ProcedureRunWorkflow &workflow_;
    QTableWidget *table_;
    QLabel *verdict_;
    QPushButton *recheck_;
};

// 2. The lab now against the run's limits (refreshed every second), the unit under test's
// identification, validated as typed, and the bench's equipment by archive registry entry,
// checked against the registry's due dates when the operator goes on (refused, naming the
// item, unless expired equipment is allowed).
class ConditionsPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ConditionsPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    void initializePage() override;
    void cleanupPage() override;
    bool validatePage() override;
    bool isComplete() const override;

private:
    void refreshLab();
    void takeIdentity();

    ProcedureRunWorkflow &workflow_;
    QLabel *lab_;
    QTimer *lab_timer_;
    QLineEdit *serial_;
    QLineEdit *model_;
    QLineEdit *operator_;
    QLineEdit *firmware_;
    QPlainTextEdit *notes_;
    QLabel *serial_problem_;
    QLineEdit *equipment_;
    QCheckBox *allow_expired_;
    QLabel *equipment_problem_;
};

// 3. The star on the principal point: live view, jog panel, "Centre the star", and the
// star's offset from the principal point.
class AlignmentPage : public QWizardPage {
    Q_OBJECT
public:
    explicit AlignmentPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    void initializePage() override;
    void cleanupPage() override;
    bool validatePage() override;

private:
    void showOffset();

    ProcedureRunWorkflow &workflow_;
    LiveViewWidget *live_view_;
    QLabel *offset_;
    QPushButton *centre_;
};

} // namespace starbench::ui
