#include "ui/mainwindow/main_window.h"

#include "ui/wizard/wizard_memory.h"

#include "core/plan/plan.h"
#include "core/plan/procedure_names.h"
#include "core/units/pixel_scale.h"
#include "hal/api/bench.h"
#include "ui/i18n/bench_description.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/liveview/sensor_controls.h"
#include "ui/log/event_log.h"
#include "ui/log/log_panel.h"
#include "ui/mainwindow/device_panel.h"
#include "ui/planner/detector_map_widget.h"
#include "ui/planner/planner_panel.h"
#include "ui/plots/centroid_plot.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/settings/settings_dialog.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/sign_in_dialog.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_memory.h"
#include "ui/wizard/wizard_settings.h"

#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

namespace starbench::ui {

MainWindow::MainWindow(hal::Bench &bench, WizardContext &wizards, WorkstationSettings &settings, EventLog *shared_log,
                       QWidget *parent)
    : QMainWindow(parent), bench_(bench), wizards_(wizards), settings_(settings)
{
    setWindowTitle(tr("StarBench — %1").arg(translatedBenchDescription(bench.description)));
    setObjectName(QStringLiteral("mainWindow"));
    resize(1500, 950);

    const hal::SensorInfo info = bench.star_sensor->info();
    const PixelScale scale = PixelScale::fromFieldOfView(Angle::degrees(info.field_of_view_deg), info.width_px);

    log_ = shared_log ? shared_log : new EventLog(this);
    acquisition_ = new LiveAcquisition(*bench.star_sensor, this);
    jog_ = new JogController(*bench.turntable, info, *log_, this);

    live_view_ = new LiveViewWidget(this);
    live_view_->setObjectName(QStringLiteral("liveView"));
    setCentralWidget(live_view_);
    sensor_controls_ = new SensorControls(*bench.star_sensor, *log_, this);
    live_view_->setSensorControls(sensor_controls_);

    planner_ = new PlannerPanel(wizards.instrument, this);
    planner_->setObjectName(QStringLiteral("plannerPanel"));
    centroid_plot_ = new CentroidPlot(this);
    centroid_plot_->setPixelScaleArcsec(scale.pixelAngle().inArcseconds());
    device_panel_ = new DevicePanel(bench, wizards.run_options.lab, this);
    addDock(tr("Turntable"), QStringLiteral("dockTurntable"), new JogPanel(*jog_, this), Qt::RightDockWidgetArea);
    addDock(tr("Planner"), QStringLiteral("dockPlanner"), planner_, Qt::RightDockWidgetArea);
    addDock(tr("Plots"), QStringLiteral("dockPlots"), centroid_plot_, Qt::BottomDockWidgetArea);
    addDock(tr("Devices"), QStringLiteral("dockDevices"), device_panel_, Qt::BottomDockWidgetArea);
    addDock(tr("Log"), QStringLiteral("dockLog"), new LogPanel(*log_, this), Qt::BottomDockWidgetArea);
    tabifyDockWidget(findChild<QDockWidget *>(QStringLiteral("dockTurntable")),
                     findChild<QDockWidget *>(QStringLiteral("dockPlanner")));
    findChild<QDockWidget *>(QStringLiteral("dockTurntable"))->raise();
    // The bottom row's widths: the centroid plot and the devices with their gauges before the log.
    resizeDocks({findChild<QDockWidget *>(QStringLiteral("dockPlots")),
                 findChild<QDockWidget *>(QStringLiteral("dockDevices")),
                 findChild<QDockWidget *>(QStringLiteral("dockLog"))},
                {600, 660, 340}, Qt::Horizontal);

    connect(acquisition_, &LiveAcquisition::frameReady, this, [this](const LiveFrame &frame) {
        live_view_->showFrame(frame);
        if (frame.spot)
            centroid_plot_->addCentroid(frame.timestamp_s, frame.spot->x_px, frame.spot->y_px);
    });
    connect(acquisition_, &LiveAcquisition::captureFailed, log_, &EventLog::error);
    connect(live_view_, &LiveViewWidget::stretchChanged, acquisition_, &LiveAcquisition::setStretch);
    connect(live_view_, &LiveViewWidget::levelsChanged, acquisition_, &LiveAcquisition::setLevels);
    connect(sensor_controls_, &SensorControls::gainApplied, acquisition_, &LiveAcquisition::setGainEPerAdu);
    connect(live_view_, &LiveViewWidget::saveFrameRequested, this, &MainWindow::chooseFitsFileForFrame);
    connect(live_view_, &LiveViewWidget::pixelClicked, jog_, &JogController::setChosenPixel);
    connect(jog_, &JogController::statusChanged, planner_,
            [this](const hal::TurntableStatus &s) { planner_->detectorMap().showTablePosition(s.position); });

    if (!wizards_.operator_session) {
        own_operator_ = new OperatorSession(this);
        wizards_.operator_session = own_operator_;
    }
    operator_label_ = new QLabel(this);
    operator_label_->setObjectName(QStringLiteral("operatorLabel"));
    statusBar()->addPermanentWidget(operator_label_);
    connect(wizards_.operator_session, &OperatorSession::changed, this, &MainWindow::showOperator);
    buildMenus();
    showOperator();
    statusBar()->showMessage(tr("IFOV %1\" (%2° / %3 px)")
                                 .arg(scale.pixelAngle().inArcseconds(), 0, 'f', 3)
                                 .arg(info.field_of_view_deg)
                                 .arg(info.width_px));
    settings_.restoreWindow(*this);
    log_->info(tr("bench ready: %1").arg(translatedBenchDescription(bench.description)));
    acquisition_->start();
}

MainWindow::~MainWindow()
{
    // A wizard still open (closed but not yet deleted, or the window destroyed without
    // closing) goes first, while everything it may touch is still here.
    if (wizard_) {
        disconnect(wizard_, nullptr, this, nullptr);
        disconnect(wizard_, nullptr, acquisition_, nullptr);
        delete wizard_.data();
    }
    acquisition_->stop();
    if (own_operator_ && wizards_.operator_session == own_operator_)
        wizards_.operator_session = nullptr;
}

QDialog *MainWindow::openSignIn()
{
    OperatorSession &session = *wizards_.operator_session;
    session.setRoles(settings_.values().operator_roles);
    // Over the open test when there is one, which waits for it to start its run.
    QWidget *over = wizard_ ? static_cast<QWidget *>(wizard_.data()) : this;
    auto *dialog = new SignInDialog(session, over);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, &session] {
        log_->info(tr("signed in: %1 (%2)").arg(session.name(), session.role()));
    });
    dialog->show();
    return dialog;
}

void MainWindow::signOut()
{
    OperatorSession &session = *wizards_.operator_session;
    if (!session.isSignedIn())
        return;
    log_->info(tr("signed out: %1").arg(session.name()));
    session.signOut();
}

void MainWindow::showOperator()
{
    const OperatorSession &session = *wizards_.operator_session;
    operator_label_->setText(session.isSignedIn() ? tr("Operator: %1 (%2)").arg(session.name(), session.role())
                                                  : tr("Nobody signed in"));
    if (sign_out_)
        sign_out_->setEnabled(session.isSignedIn());
}

void MainWindow::buildMenus()
{
    auto *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open session…"), QKeySequence::Open, this, &MainWindow::chooseSessionToOpen);
    file->addAction(tr("Session &library…"), this, [this] { openReviewer(); });
    file->addAction(tr("&Resume an open session…"), this, &MainWindow::chooseSessionToResume)
        ->setObjectName(QStringLiteral("actionResumeSession"));
    file->addSeparator();
    file->addAction(tr("Sign &in…"), this, [this] { openSignIn(); })->setObjectName(QStringLiteral("actionSignIn"));
    sign_out_ = file->addAction(tr("Sign &out"), this, &MainWindow::signOut);
    sign_out_->setObjectName(QStringLiteral("actionSignOut"));
    sign_out_->setEnabled(wizards_.operator_session->isSignedIn());
    file->addSeparator();
    file->addAction(tr("&Settings…"), QKeySequence::Preferences, this, &MainWindow::openSettings);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    auto *test = menuBar()->addMenu(tr("&Test"));
    for (Procedure p : kProcedureNames.values()) {
        QAction *action = test->addAction(procedureTitle(p) + QStringLiteral("…"), this,
                                          [this, p] { openWizard(static_cast<int>(p)); });
        action->setObjectName(QStringLiteral("actionTest_%1").arg(QString::fromStdString(procedureName(p))));
        test_actions_ << action;
    }
    test->setToolTipsVisible(true);

    auto *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        view->addAction(dock->toggleViewAction());
}

ProcedureWizard *MainWindow::openWizard(int procedure)
{
    if (wizard_) {
        log_->info(tr("a test is already open (%1): finish or close it before starting another").arg(wizard_->windowTitle()));
        wizard_->raise();
        wizard_->activateWindow();
        return wizard_;
    }
    const auto chosen = static_cast<Procedure>(procedure);
    acquisition_->stop();
    applyWorkstationValues(settings_.values(), wizards_);
    wizards_.memory = &settings_.store();
    adoptWizard(makeProcedureWizard(chosen, wizards_, this), chosen);
    log_->info(tr("wizard opened: %1").arg(procedureTitle(chosen)));
    wizard_->show();
    if (!wizards_.operator_session->isSignedIn())
        openSignIn();  // once per workstation session: the test records who ran it
    return wizard_;
}

ProcedureWizard *MainWindow::adoptWizard(ProcedureWizard *wizard, Procedure procedure)
{
    wizard_ = wizard;
    wizard_->setAttribute(Qt::WA_DeleteOnClose);
    connect(wizard_, &QObject::destroyed, acquisition_, [this] { acquisition_->start(); });
    connect(wizard_, &QObject::destroyed, this, [this] { releaseBench(); });
    connect(wizard_, &ProcedureWizard::logEntry, log_, [this](EventLog::Level level, const QString &text) {
        log_->append({QDateTime::currentDateTime(), level, text});
    });
    holdBenchFor(procedureTitle(procedure));
    return wizard_;
}

ProcedureWizard *MainWindow::resumeSession(const QString &session_path, QString *problem)
{
    const auto refuse = [&](const QString &why) -> ProcedureWizard * {
        log_->warning(tr("resume %1 refused: %2").arg(session_path, why));
        if (problem)
            *problem = why;
        return nullptr;
    };
    if (wizard_)
        return refuse(tr("a test is already open (%1): finish or close it first").arg(wizard_->windowTitle()));
    if (!wizards_.open_resumable)
        return refuse(tr("this workstation cannot resume sessions"));
    applyWorkstationValues(settings_.values(), wizards_);
    wizards_.memory = &settings_.store();
    ResumableRun recorded;
    std::optional<Procedure> procedure;
    try {
        recorded = wizards_.open_resumable(session_path);
        procedure = procedureFromName(recorded.session->header().procedure);
    } catch (const std::exception &e) {
        return refuse(QString::fromUtf8(e.what()));
    }
    if (!procedure)
        return refuse(tr("the session's procedure \"%1\" is not known")
                          .arg(QString::fromStdString(recorded.session->header().procedure)));
    acquisition_->stop();
    adoptWizard(makeProcedureWizard(*procedure, wizards_, this), *procedure);
    const QString why = wizard_->resumeRun(std::move(recorded));
    if (!why.isEmpty()) {
        delete wizard_.data();
        return refuse(why);
    }
    log_->info(tr("resumed: %1 in %2").arg(session_path, procedureTitle(*procedure)));
    wizard_->show();
    return wizard_;
}

void MainWindow::chooseSessionToResume()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Resume an open session"), wizards_.sessions_folder,
                                                      tr("StarBench sessions (*.starbench)"));
    if (path.isEmpty())
        return;
    QString problem;
    if (!resumeSession(path, &problem))
        QMessageBox::warning(this, tr("Resume an open session"), tr("The session cannot be resumed: %1").arg(problem));
}

void MainWindow::holdBenchFor(const QString &test_title)
{
    jog_->setHeldBy(tr("the bench is held by the open test (%1): its table is driven by the test until it is "
                       "closed; Stop and EMERGENCY STOP still act")
                        .arg(test_title));
    live_view_->showResting(tr("live view resting: the open test (%1) uses the sensor").arg(test_title));
    sensor_controls_->setHeldBy(tr("the open test (%1) holds the sensor").arg(test_title));
    const QString why = tr("A test is open (%1): finish or close it first").arg(test_title);
    for (QAction *action : test_actions_) {
        action->setEnabled(false);
        action->setToolTip(why);
        action->setStatusTip(why);
    }
}

void MainWindow::releaseBench()
{
    jog_->setHeldBy({});
    sensor_controls_->setHeldBy({});
    for (QAction *action : test_actions_) {
        action->setEnabled(true);
        action->setToolTip({});  // back to Qt's default, the action's text
        action->setStatusTip({});
    }
}

ProcedureWizard *MainWindow::openWizardWindow() const
{
    return wizard_.data();
}

ReviewerWindow *MainWindow::openReviewer(const QString &session_path)
{
    if (!reviewer_) {
        reviewer_ = new ReviewerWindow(wizards_.sessions_folder, this);
        reviewer_->setAttribute(Qt::WA_DeleteOnClose);
        reviewer_->setWindowFlag(Qt::Window);
        // Its library's Resume… goes through File > Resume's checks.
        reviewer_->setResumeHandler([this](const QString &path) {
            QString problem;
            return resumeSession(path, &problem) ? QString() : problem;
        });
    }
    if (!session_path.isEmpty())
        reviewer_->openSessionFile(session_path);
    reviewer_->show();
    reviewer_->raise();
    return reviewer_;
}

void MainWindow::chooseSessionToOpen()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), wizards_.sessions_folder,
                                                      tr("StarBench sessions (*.starbench)"));
    if (!path.isEmpty())
        openReviewer(path);
}

FrameBenchState MainWindow::benchStateNow() const
{
    FrameBenchState state;
    state.utc = QDateTime::currentDateTimeUtc();
    state.exposure_ms = sensor_controls_->exposureMs();
    state.gain_e_per_adu = sensor_controls_->gainEPerAdu();
    state.table_rotation_deg = jog_->status().position.rotation_deg;
    state.table_tilt_deg = jog_->status().position.tilt_deg;
    // The lab as the device panel last read it (no read of our own on the UI thread).
    if (const auto *monitor = device_panel_->findChild<DeviceMonitor *>()) {
        if (const auto &lab = monitor->rows()[DeviceMonitor::kLabRow].reading.environment)
            state.lab_temperature_c = lab->temperature_c;
    }
    state.bench = QString::fromStdString(bench_.description);
    // The unit under test: the one the last test started at this workstation ran on.
    const UnitIdentity unit = WizardMemory(settings_.store()).lastUnit();
    state.sensor_model = unit.model;
    state.sensor_serial = unit.serial;
    return state;
}

bool MainWindow::saveLiveFrameAs(const QString &path)
{
    const LiveFrame &frame = live_view_->shownFrame();
    if (!frame.raw) {
        log_->warning(tr("save frame as FITS refused: no frame shown yet"));
        return false;
    }
    try {
        saveFrameAsFits(path, *frame.raw, benchStateNow(), bench_.clock->nowS());
    } catch (const std::exception &e) {
        log_->error(tr("frame %1 not saved: %2").arg(frame.raw->sequence).arg(QString::fromUtf8(e.what())));
        return false;
    }
    log_->info(tr("frame %1 saved as FITS: %2").arg(frame.raw->sequence).arg(path));
    return true;
}

void MainWindow::chooseFitsFileForFrame()
{
    const LiveFrame &frame = live_view_->shownFrame();
    if (!frame.raw)
        return;
    const QString folder = wizards_.sessions_folder.isEmpty() ? QDir::homePath() : wizards_.sessions_folder;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save frame as FITS"),
        QDir(folder).filePath(defaultFitsName(frame.raw->sequence, QDateTime::currentDateTimeUtc())),
        tr("FITS images (*.fits *.fit)"));
    if (!path.isEmpty())
        saveLiveFrameAs(path);
}

void MainWindow::openSettings()
{
    const QString language_before = settings_.values().language;
    SettingsDialog dialog(settings_, shipped_profiles_, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    log_->info(tr("settings saved: the specification limits and the sessions folder apply from the next test "
                  "opened; the bench and profile when StarBench next starts"));
    if (const QString language = settings_.values().language; language != language_before)
        emit languageChosen(language);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (wizard_ && !wizard_->close()) {
        event->ignore();
        return;
    }
    settings_.saveWindow(*this);
    event->accept();
}

QDockWidget *MainWindow::addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(content);
    addDockWidget(area, dock);
    return dock;
}

} // namespace starbench::ui
