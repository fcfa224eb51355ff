// Builds the real main window on a real-time simulated bench, offscreen, and drives it
// as an operator would: the live view fills, jogging moves the table and the star,
// a target beyond the limits is refused, the emergency stop halts the table; the menus
// open the wizards (the live view resting meanwhile) and the reviewer; the layout is
// kept in the settings.
#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "app/wizard_setup.h"
#include "core/plan/plan.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/log/event_log.h"
#include "ui/mainwindow/main_window.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"

#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QLineEdit>
#include <QTimer>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "workstation_rig.h"

using namespace starbench;

class MainWindowSmokeTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        rig_ = std::make_unique<WorkstationRig>(3);
        window_ = std::make_unique<ui::MainWindow>(rig_->bench, *rig_->wizards, *rig_->settings);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }
    void cleanup()
    {
        window_.reset();  // may already be gone
        rig_.reset();
    }

    void theTestMenuOffersEveryProcedureAndAWizardRestsTheLiveView()
    {
        for (const char *name : {"te-static", "te-single", "hsfe", "lsfe", "acceptance", "sensitivity", "rate"})
            QVERIFY2(window_->findChild<QAction *>(QStringLiteral("actionTest_%1").arg(QLatin1String(name))), name);
        QTRY_VERIFY_WITH_TIMEOUT(window_->liveAcquisition().isRunning(), 2000);
        window_->findChild<QAction *>(QStringLiteral("actionTest_hsfe"))->trigger();
        ui::ProcedureWizard *wizard = window_->openWizardWindow();
        QVERIFY(wizard);
        QVERIFY(wizard->isVisible());
        QVERIFY(!window_->liveAcquisition().isRunning());
        QCOMPARE(window_->openWizard(0), wizard);  // one at a time
        wizard->reject();  // not running: closes without asking
        QTRY_VERIFY_WITH_TIMEOUT(!window_->openWizardWindow(), 5000);
        QVERIFY(window_->liveAcquisition().isRunning());
    }

    void destroyingTheWindowWithAWizardOpenIsSafe()
    {
        ui::ProcedureWizard *wizard = window_->openWizard(0);
        QVERIFY(wizard);
        QPointer<ui::ProcedureWizard> watched(wizard);
        window_.reset();
        QVERIFY(watched.isNull());
    }

    void theReviewerOpensOnTheSessionsFolder()
    {
        ui::ReviewerWindow *reviewer = window_->openReviewer();
        QVERIFY(reviewer);
        QVERIFY(reviewer->isVisible());
        QCOMPARE(window_->openReviewer(), reviewer);
        reviewer->close();
    }

    void closingKeepsTheLayoutInTheSettings()
    {
        QVERIFY(rig_->settings->windowState().isEmpty());
        QVERIFY(window_->close());
        QVERIFY(!rig_->settings->windowState().isEmpty());
        QVERIFY(!rig_->settings->windowGeometry().isEmpty());
    }

    void hasEveryDock()
    {
        for (const char *name : {"dockTurntable", "dockPlanner", "dockPlots", "dockDevices", "dockLog"}) {
            auto *dock = window_->findChild<QDockWidget *>(QString::fromLatin1(name));
            QVERIFY2(dock, name);
            QVERIFY(dock->isVisible());
        }
    }

    void liveViewShowsFramesWithTheStar()
    {
        QTRY_VERIFY_WITH_TIMEOUT(window_->liveView().framesShown() >= 2, 15000);
        const ui::LiveFrame &frame = window_->liveAcquisition().lastFrame();
        QVERIFY(!frame.preview.isNull());
        QCOMPARE(frame.preview.width(), 512);
        QVERIFY(frame.spot.has_value());
        // At table (0, 0) the star sits on the principal point (1023.5, 1023.5).
        QVERIFY(std::abs(frame.spot->x_px - 1023.5) < 0.3);
        QVERIFY(std::abs(frame.spot->y_px - 1023.5) < 0.3);
        auto *readout = window_->findChild<QLabel *>(QStringLiteral("liveReadout"));
        QVERIFY(readout->text().contains(QStringLiteral("SNR")));
    }

    void jogButtonMovesTheTableAndTheStar()
    {
        QTRY_VERIFY_WITH_TIMEOUT(window_->liveView().framesShown() >= 1, 15000);
        auto *step = window_->findChild<QComboBox *>(QStringLiteral("jogStep"));
        step->setCurrentIndex(2);  // 0.1 deg
        auto *position = window_->findChild<QLabel *>(QStringLiteral("jogPositionRotation"));
        const QString before = position->text();
        QTest::mouseClick(window_->findChild<QPushButton *>(QStringLiteral("jogPlusRotation")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!rig_->bench.turntable->status().moving, 5000);
        QVERIFY(std::abs(rig_->bench.turntable->status().position.rotation_deg - 0.1) < 1e-3);
        // The readout shows degrees first: "0.10000°  (360.0")", give or take the table's jitter.
        auto shown_deg = [position] { return position->text().section(QChar(0x00B0), 0, 0).trimmed().toDouble(); };
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(shown_deg() - 0.1) < 1e-3, 2000);
        QVERIFY(position->text() != before);

        // 0.1 deg of rotation moves the star f * tan(0.1 deg) = 10.14 px along +x. Frames
        // exposed before the move ended may still be on their way to the view: wait for the
        // first one that shows the star where the table now puts it.
        const auto spot_x = [this] {
            const auto &spot = window_->liveAcquisition().lastFrame().spot;
            return spot ? spot->x_px : -1.0;
        };
        QTRY_VERIFY2_WITH_TIMEOUT(std::abs(spot_x() - (1023.5 + 10.135)) < 0.3, qPrintable(QString::number(spot_x())),
                                  15000);
        const auto &spot = window_->liveAcquisition().lastFrame().spot;
        QVERIFY(spot.has_value());
        QVERIFY(std::abs(spot->y_px - 1023.5) < 0.3);
    }

    void keyboardJogNeedsTheModifier()
    {
        QTest::keyClick(window_.get(), Qt::Key_Down);
        QTest::qWait(200);
        QVERIFY(std::abs(rig_->bench.turntable->status().position.tilt_deg) < 1e-3);
        QTest::keyClick(window_.get(), Qt::Key_Down, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(rig_->bench.turntable->status().position.tilt_deg - 0.1) < 1e-3, 5000);
    }

    void targetOutsideTheLimitsIsRefusedWithAMessage()
    {
        QVERIFY(!window_->jogController().moveTo({45.0, 0.0}));
        auto *message = window_->findChild<QLabel *>(QStringLiteral("jogMessage"));
        QVERIFY(message->text().contains(QStringLiteral("outside the soft limits")));
        QVERIFY(!rig_->bench.turntable->status().moving);
        QCOMPARE(window_->eventLog().entries().back().level, ui::EventLog::Level::Warning);
    }

    void emergencyStopHaltsTheTable()
    {
        window_->jogController().moveTo({5.0, 0.0});
        QTRY_VERIFY_WITH_TIMEOUT(rig_->bench.turntable->status().moving, 2000);
        QTest::mouseClick(window_->findChild<QPushButton *>(QStringLiteral("jogEmergencyStop")), Qt::LeftButton);
        const auto halted = rig_->bench.turntable->status();
        QVERIFY(halted.faulted);
        QVERIFY(!halted.moving);
        QVERIFY(halted.position.rotation_deg < 5.0);
        QTest::qWait(200);
        QVERIFY(std::abs(rig_->bench.turntable->status().position.rotation_deg - halted.position.rotation_deg) < 1e-3);
        auto *state = window_->findChild<QLabel *>(QStringLiteral("jogState"));
        QTRY_VERIFY(state->text().contains(QStringLiteral("FAULT")));
        QVERIFY(!window_->jogController().jog(hal::TurntableAxis::Rotation, +1));
        QTest::mouseClick(window_->findChild<QPushButton *>(QStringLiteral("jogClearFault")), Qt::LeftButton);
        QVERIFY(window_->jogController().jog(hal::TurntableAxis::Rotation, +1));
    }

    // One device, one controller: an open test holds the bench. The window's table controls
    // refuse and say why (Stop and EMERGENCY STOP still act), the live view says it rests,
    // and the Test menu says why it offers nothing; all of it ends with the test.
    void anOpenTestHoldsTheBenchFromTheWindow()
    {
        ui::ProcedureWizard *wizard = window_->openWizard(int(Procedure::TeSingle));
        QVERIFY(wizard);
        auto *hsfe = window_->findChild<QAction *>(QStringLiteral("actionTest_hsfe"));
        QVERIFY(!hsfe->isEnabled());
        QVERIFY2(hsfe->toolTip().contains(QStringLiteral("A test is open")), qPrintable(hsfe->toolTip()));
        QVERIFY2(window_->liveView().readoutText().contains(QStringLiteral("resting")),
                 qPrintable(window_->liveView().readoutText()));
        auto *message = window_->findChild<QLabel *>(QStringLiteral("jogMessage"));
        QVERIFY2(message->text().contains(QStringLiteral("held by the open test")), qPrintable(message->text()));
        QVERIFY(!window_->jogController().jog(hal::TurntableAxis::Rotation, +1));
        QVERIFY(!window_->jogController().moveTo({1.0, 0.0}));
        QVERIFY(!rig_->bench.turntable->status().moving);
        QVERIFY(!window_->findChild<QPushButton *>(QStringLiteral("jogClearFault"))->isEnabled());
        auto *estop = window_->findChild<QPushButton *>(QStringLiteral("jogEmergencyStop"));
        QVERIFY(estop->isEnabled());
        QTest::mouseClick(estop, Qt::LeftButton);
        QVERIFY(rig_->bench.turntable->status().faulted);  // the stop acts while held
        window_->jogController().clearFault();             // the clear does not
        QVERIFY(rig_->bench.turntable->status().faulted);

        // What the test tells the log (its run's start and end, the save, the report) lands
        // in the window's log.
        emit wizard->logEntry(ui::EventLog::Level::Warning, QStringLiteral("te-single: run ended: aborted"));
        QCOMPARE(window_->eventLog().entries().back().text, QStringLiteral("te-single: run ended: aborted"));
        QCOMPARE(window_->eventLog().entries().back().level, ui::EventLog::Level::Warning);

        wizard->reject();
        QTRY_VERIFY_WITH_TIMEOUT(!window_->openWizardWindow(), 5000);
        QVERIFY(hsfe->isEnabled());
        window_->jogController().clearFault();
        QVERIFY(!rig_->bench.turntable->status().faulted);
        QVERIFY(window_->jogController().jog(hal::TurntableAxis::Rotation, +1));
    }

    // Limits saved in Settings reach the next wizard without a restart; a wizard already
    // open keeps the limits it started with; the log says what applies when.
    void limitsSavedInSettingsReachTheNextWizard()
    {
        QTimer::singleShot(0, [] {
            auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto *limit = dialog->findChild<QLineEdit *>(QStringLiteral("settingsLimit:te_single.x"));
            QVERIFY(limit);
            limit->setText(QStringLiteral("1.5"));
            dialog->accept();
        });
        window_->openSettings();
        QCOMPARE(rig_->settings->values().limits_arcsec.value(QStringLiteral("te_single.x")), 1.5);
        const QString saved = window_->eventLog().entries().back().text;
        QVERIFY2(saved.contains(QStringLiteral("specification limits")) && saved.contains(QStringLiteral("next test")),
                 qPrintable(saved));

        ui::ProcedureWizard *wizard = window_->openWizard(0);
        QVERIFY(wizard);
        QCOMPARE(rig_->wizards->limits.count("te_single.x"), std::size_t(1));
        QCOMPARE(rig_->wizards->limits.at("te_single.x"), 1.5);
        QCOMPARE(rig_->wizards->sessions_folder, rig_->folder.path());  // none set: the application's stays

        ui::WorkstationValues values = rig_->settings->values();
        values.limits_arcsec[QStringLiteral("te_single.x")] = 2.5;
        rig_->settings->setValues(values);
        QCOMPARE(rig_->wizards->limits.at("te_single.x"), 1.5);
        wizard->reject();
        QTRY_VERIFY_WITH_TIMEOUT(!window_->openWizardWindow(), 5000);
        QVERIFY(window_->openWizard(0));
        QCOMPARE(rig_->wizards->limits.at("te_single.x"), 2.5);
    }

    // The window's simulated bench runs on the real-time clock, a wizard's run on a fresh
    // virtual-clock bench: the session header describes the bench the run used, exactly
    // as `starbench run` describes it.
    void aWizardRunOnTheSimulatedBenchIsDescribedOnTheVirtualClock()
    {
        app::BenchChoice choice;
        choice.seed = 4;
        choice.clock = app::BenchClock::RealTime;
        hal::Bench bench = app::makeBench(choice);
        QVERIFY(bench.description.find("real-time clock") != std::string::npos);
        ui::WizardContext wizards(bench);
        app::setUpWizardContext(choice, bench, {}, "test", wizards);
        QVERIFY(wizards.open_run_bench);
        const hal::Bench run_bench = wizards.open_run_bench();
        QVERIFY2(run_bench.description.find("virtual clock") != std::string::npos, run_bench.description.c_str());
        QVERIFY2(wizards.bench_json.find("virtual clock") != std::string::npos, wizards.bench_json.c_str());
        QVERIFY2(wizards.bench_json.find("real-time clock") == std::string::npos, wizards.bench_json.c_str());
        app::BenchChoice cli_choice = choice;
        cli_choice.clock = app::BenchClock::Virtual;
        QCOMPARE(wizards.bench_json, app::sessionBenchJson(cli_choice, run_bench.description));
        QCOMPARE(wizards.seed, std::uint64_t(4));
    }

private:
    std::unique_ptr<WorkstationRig> rig_;
    std::unique_ptr<ui::MainWindow> window_;
};

QTEST_MAIN(MainWindowSmokeTest)
#include "main_window_smoke_test.moc"
