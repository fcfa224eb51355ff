#pragma once

#include "core/campaign/campaign_result.h"
#include "core/run/runner.h"
#include "core/session/session_records.h"

#include <QMap>
#include <QPointer>
#include <QWizardPage>

class QFormLayout;
class QLabel;
class QLineEdit;
class QMessageBox;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSplitter;
class QTableWidget;
class QVBoxLayout;
class QwtPlot;

namespace starbench::ui {

class AnalysisPlotsView;
class CentroidPlot;
class DetectorMapWidget;
class LivePlotView;
class ProcedureRunWorkflow;
struct PlannerField;

// 4. The procedure's plan parameters, checked as typed; the dry run (limits, duration,
// travel) is recomputed at every change and Start stays disabled while it rejects the plan.
class ParametersPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ParametersPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    bool isComplete() const override;
    bool validatePage() override;

private:
    void showPreview();
    // The editor of one field: a check box (a flag), a row of check boxes
    // "paramChoice:<key>:<name>" (a set of choices, the rate axes), else a line edit.
    QWidget *makeEditor(const PlannerField &field, QFormLayout &form, const QString &label);
    // Acceptance's check box per procedure it can include ("include:<procedure>").
    void addIncludes(QFormLayout &form);
    // Shows the rows of the fields the plan uses now (acceptance's with the parts included).
    void showUsedRows();

    ProcedureRunWorkflow &workflow_;
    QFormLayout *form_;
    QMap<QString, QWidget *> editors_;  // by field key, the rows shown or hidden
    QLabel *status_;
    DetectorMapWidget *map_;
};

// 5. The run on its worker thread: the step list (each part waiting, running, done, failed
// or skipped, and the analysis), progress, step n/N, ETA, pause, resume, abort, the live
// centroid and lab plots, and the procedure's analysis plots of the steps so far.
class RunPage : public QWizardPage {
    Q_OBJECT
public:
    explicit RunPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    bool isComplete() const override;

private:
    void showProgress(const RunProgress &progress);
    void addStep(const StepRecords &step);
    void addRunEvent(const RunEvent &event);
    void listEvent(const EventRecord &event);
    void showAnalysing();
    void showEnd();
    // The part list: each part's status and steps, and the analysis'.
    void showParts();
    // Connects the page to the workflow's current run (again for the next unit's).
    void bindRun();
    // The operator's Clear turntable fault while the run is held.
    void clearFault();

    ProcedureRunWorkflow &workflow_;
    QProgressBar *bar_;
    QLabel *step_;
    QLabel *eta_;
    QLabel *state_;
    QPushButton *pause_;
    QPushButton *resume_;
    QPushButton *abort_;
    QPushButton *clear_fault_;
    QPointer<QMessageBox> hold_notice_;  // open while the run is held for a person
    CentroidPlot *centroids_;
    QwtPlot *environment_;
    LivePlotView *environment_zoom_;
    AnalysisPlotsView *analysis_;
    QListWidget *events_;
    QTableWidget *parts_;
};

// 6. The unit's overall verdict, the figures with pass/fail per specification limit, the
// final analysis plots, the session's path, "Save result" (the analysis into the session),
// "Report..." and "Next unit" (the serial of the next unit, the rest kept) with the units
// tested so far.
class ResultsPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ResultsPage(ProcedureRunWorkflow &workflow, QWidget *parent = nullptr);
    void initializePage() override;

private:
    void showVerdict(UnitVerdict verdict);
    void save();
    void report();
    void writeReport(const QString &path);
    void nextUnit();
    void showTestedUnits();

    ProcedureRunWorkflow &workflow_;
    QSplitter *split_;
    QTableWidget *figures_;
    AnalysisPlotsView *plots_;
    QLabel *verdict_;  // the unit's overall verdict, above the figures
    QLabel *session_;
    QLabel *status_;
    QPushButton *save_;
    QPushButton *report_;
    QLineEdit *next_serial_;   // the next unit's serial
    QPushButton *next_unit_;
    QLabel *tested_units_;     // the units of this wizard so far, with their verdicts
};

// "1:02:03" from seconds.
QString formatBenchTime(double seconds);

} // namespace starbench::ui
