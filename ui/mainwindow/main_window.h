#pragma once

#include "ui/liveview/frame_fits.h"

#include <QMainWindow>
#include <QPointer>
#include <QStringList>

class QAction;
class QDialog;
class QLabel;

namespace starbench::hal {
struct Bench;
}

namespace starbench {
enum class Procedure;
}

namespace starbench::ui {

class CentroidPlot;
class DevicePanel;
class SensorControls;
class EventLog;
class JogController;
class LiveAcquisition;
class LiveViewWidget;
class OperatorSession;
class PlannerPanel;
class ReviewerWindow;
class ProcedureWizard;
class WorkstationSettings;
struct WizardContext;

// The workstation's main window: the live star-spot view in the centre, and docks for
// the turntable jog, the planner, the plots, the devices and the log; menus open the test
// wizards, the session reviewer and the settings. It wires the workflow classes to their
// widgets and holds no logic of its own. `wizards` and `settings` must outlive it. The
// operator signs in once per workstation session (File > Sign in, or when the first test
// opens: WizardContext::operator_session, which the window makes when the context has none).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `shared_log`, when given, outlives the window and keeps its entries across windows
    // (a language switch rebuilds the window); otherwise the window keeps its own.
    MainWindow(hal::Bench &bench, WizardContext &wizards, WorkstationSettings &settings, EventLog *shared_log = nullptr,
               QWidget *parent = nullptr);
    ~MainWindow() override;

    LiveAcquisition &liveAcquisition() { return *acquisition_; }
    JogController &jogController() { return *jog_; }
    LiveViewWidget &liveView() { return *live_view_; }
    EventLog &eventLog() { return *log_; }
    PlannerPanel &plannerPanel() { return *planner_; }
    SensorControls &sensorControls() { return *sensor_controls_; }
    CentroidPlot &centroidPlot() { return *centroid_plot_; }
    // Writes the frame on screen with the bench's state in its header; false (and logged) when it cannot.
    bool saveLiveFrameAs(const QString &path);

    // The simulator profiles the settings dialog offers (the application's shipped ones).
    void setShippedProfiles(const QStringList &names) { shipped_profiles_ = names; }

    // The test wizard of a procedure (core/plan Procedure as int), one at a time: while it
    // is open the window's live acquisition rests, so that only the wizard uses the sensor.
    ProcedureWizard *openWizard(int procedure);
    ProcedureWizard *openWizardWindow() const;
    // File > Resume: the OPEN session at `session_path` continued in its procedure's
    // wizard, from the run page, with the checks of `starbench run --resume`. Returns the
    // wizard, or null with `problem` saying why not (a test already open, a closed session,
    // a bench that cannot be opened...).
    ProcedureWizard *resumeSession(const QString &session_path, QString *problem = nullptr);
    // The session reviewer on the sessions folder; with a path, that session opened in it.
    ReviewerWindow *openReviewer(const QString &session_path = {});
    void openSettings();
    // File > Sign in: the operator and role every test records until Sign out. Opens the
    // dialog and returns it (non-blocking); it signs in when accepted.
    QDialog *openSignIn();
    void signOut();

signals:
    // The operator saved the settings with another language (WorkstationShell applies it).
    void languageChosen(const QString &language);

protected:
    // Closing with a wizard open closes the wizard first (which asks during a run), and
    // stays open if the wizard does.
    void closeEvent(QCloseEvent *event) override;

private:
    QDockWidget *addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area);
    void buildMenus();
    // One device, one controller: while a test is open it holds the bench; the window's
    // table controls refuse (Stop and EMERGENCY STOP excepted), its live view rests and
    // says so, and the Test menu says why it offers nothing.
    void holdBenchFor(const QString &test_title);
    void releaseBench();
    void chooseSessionToOpen();
    void chooseSessionToResume();
    // The wizard's window, wired to the window (log, live view, bench hold).
    ProcedureWizard *adoptWizard(ProcedureWizard *wizard, Procedure procedure);
    void showOperator();
    void chooseFitsFileForFrame();
    FrameBenchState benchStateNow() const;

    hal::Bench &bench_;
    WizardContext &wizards_;
    WorkstationSettings &settings_;
    QStringList shipped_profiles_;
    EventLog *log_;
    LiveAcquisition *acquisition_;
    JogController *jog_;
    LiveViewWidget *live_view_;
    PlannerPanel *planner_;
    CentroidPlot *centroid_plot_;
    DevicePanel *device_panel_;
    SensorControls *sensor_controls_;
    QPointer<ProcedureWizard> wizard_;
    QList<QAction *> test_actions_;
    QPointer<ReviewerWindow> reviewer_;
    // The context's operator session; made here (and owned) when the context has none.
    OperatorSession *own_operator_ = nullptr;
    QAction *sign_out_ = nullptr;
    QLabel *operator_label_ = nullptr;
};

} // namespace starbench::ui
