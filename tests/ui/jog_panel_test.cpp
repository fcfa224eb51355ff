// The jog panel and its controller on a simulated bench with the virtual clock, built as
// the application builds it: buttons, the wheel and Ctrl+arrow keys move the table by the
// step (plain arrows do not), the emergency stop halts a long move mid-way, a target
// outside the soft limits is refused, and the limit and fault indicators turn on.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/log/event_log.h"

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWheelEvent>
#include <QtTest>
#include <qwt_wheel.h>

#include "jog_rig.h"

using namespace starbench;

namespace {
constexpr double kReadbackTolDeg = 1e-4;  // 0.36": the simulated table's jitter is 0.1" RMS
}

class JogPanelTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        rig_ = std::make_unique<JogRig>(5);
        QVERIFY(QTest::qWaitForWindowExposed(rig_->panel.get()));
        rig_->panel->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(rig_->panel.get()));
    }
    void cleanup() { rig_.reset(); }

    void stepPresetsAreTheMethodsSteps()
    {
        const auto &steps = rig_->jog->steps();
        QCOMPARE(steps.size(), qsizetype(4));
        // 20 deg / 2048 px: 35.156" per pixel; the micro-step is a third of it.
        QVERIFY(std::abs(rig_->jog->pixelAngleArcsec() - 20.0 * 3600.0 / 2048.0) < 1e-9);
        QVERIFY(std::abs(steps[0].step_deg * 3600.0 - rig_->jog->pixelAngleArcsec() / 3.0) < 1e-9);
        QVERIFY(std::abs(steps[1].step_deg * 3600.0 - rig_->jog->pixelAngleArcsec()) < 1e-9);
        QCOMPARE(steps[2].step_deg, 0.1);
        QCOMPARE(steps[3].step_deg, 1.0);
    }

    void buttonsMoveTheTableByTheStep()
    {
        chooseStep(2);  // 0.1 deg
        click("jogPlusRotation");
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg - 0.1) < kReadbackTolDeg);
        click("jogMinusTilt");
        click("jogMinusTilt");
        QVERIFY(settle());
        QVERIFY(std::abs(position().tilt_deg + 0.2) < kReadbackTolDeg);
        QVERIFY(std::abs(position().rotation_deg - 0.1) < kReadbackTolDeg);

        chooseStep(0);  // micro-step, 11.7"
        click("jogPlusRotation");
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg - (0.1 + rig_->jog->stepDeg())) < kReadbackTolDeg);
        // The readout shows the new position in degrees and arcseconds.
        auto *readout = rig_->panel->findChild<QLabel *>(QStringLiteral("jogPositionRotation"));
        auto shown_deg = [readout] { return readout->text().section(QChar(0x00B0), 0, 0).trimmed().toDouble(); };
        QTRY_VERIFY(std::abs(shown_deg() - position().rotation_deg) < kReadbackTolDeg);
        QVERIFY(readout->text().contains(QStringLiteral("\"")));
    }

    void theWheelJogsOneStepPerNotch()
    {
        chooseStep(3);  // 1 deg
        auto *wheel = rig_->panel->findChild<QwtWheel *>(QStringLiteral("jogWheelRotation"));
        QVERIFY(wheel);
        turn(wheel, +1);
        QVERIFY(settle());
        QVERIFY2(std::abs(position().rotation_deg - 1.0) < kReadbackTolDeg, qPrintable(QString::number(position().rotation_deg)));
        turn(wheel, -1);
        turn(wheel, -1);
        QVERIFY(settle());
        QVERIFY2(std::abs(position().rotation_deg + 1.0) < kReadbackTolDeg, qPrintable(QString::number(position().rotation_deg)));
    }

    void ctrlArrowsJogAndPlainArrowsDoNot()
    {
        chooseStep(2);
        for (Qt::Key key : {Qt::Key_Left, Qt::Key_Right, Qt::Key_Up, Qt::Key_Down})
            QTest::keyClick(rig_->panel.get(), key);
        // A wheel never takes the focus, and swallows a key sent to it all the same.
        auto *wheel = rig_->panel->findChild<QwtWheel *>(QStringLiteral("jogWheelTilt"));
        QCOMPARE(wheel->focusPolicy(), Qt::NoFocus);
        QTest::keyClick(wheel, Qt::Key_Right);
        QVERIFY(!rig_->bench.turntable->status().moving);
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg) < kReadbackTolDeg);
        QVERIFY(std::abs(position().tilt_deg) < kReadbackTolDeg);

        QTest::keyClick(rig_->panel.get(), Qt::Key_Right, Qt::ControlModifier);
        QTest::keyClick(rig_->panel.get(), Qt::Key_Down, Qt::ControlModifier);
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg - 0.1) < kReadbackTolDeg);
        QVERIFY(std::abs(position().tilt_deg - 0.1) < kReadbackTolDeg);
        QTest::keyClick(rig_->panel.get(), Qt::Key_Up, Qt::ControlModifier);
        QTest::keyClick(rig_->panel.get(), Qt::Key_Left, Qt::ControlModifier);
        QTest::keyClick(rig_->panel.get(), Qt::Key_Left, Qt::ControlModifier);
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg + 0.1) < kReadbackTolDeg);
        QVERIFY(std::abs(position().tilt_deg) < kReadbackTolDeg);
    }

    void emergencyStopHaltsALongMoveMidWay()
    {
        QVERIFY(rig_->jog->moveTo({10.0, 0.0}));
        // 10 deg at 10 deg/s takes over a second: let 0.4 s pass, then stop it.
        QVERIFY(!rig_->bench.turntable->waitUntilStopped(std::chrono::milliseconds(400)));
        QVERIFY(rig_->bench.turntable->status().moving);
        click("jogEmergencyStop");
        const hal::TurntableStatus halted = rig_->bench.turntable->status();
        QVERIFY(!halted.moving);
        QVERIFY(halted.faulted);
        QVERIFY2(halted.position.rotation_deg > 0.5 && halted.position.rotation_deg < 9.5,
                 qPrintable(QString::number(halted.position.rotation_deg)));
        QVERIFY(settle());
        // Held where it halted, give or take the ringing of the abrupt stop (2" amplitude).
        QVERIFY(std::abs(position().rotation_deg - halted.position.rotation_deg) < 1e-3);
        auto *state = rig_->panel->findChild<QLabel *>(QStringLiteral("jogState"));
        QTRY_VERIFY(state->text().contains(QStringLiteral("FAULT")));
        QVERIFY(state->styleSheet().contains(QStringLiteral("#c62828")));
        // The stop is logged as an error, not as news.
        bool logged = false;
        for (const ui::EventLog::Entry &e : rig_->log->entries())
            logged = logged || (e.text.startsWith(QStringLiteral("EMERGENCY STOP")) && e.level == ui::EventLog::Level::Error);
        QVERIFY(logged);
        // Latched until cleared: a jog is refused (and says so), then works after "Clear
        // fault", and the refusal no longer shows.
        auto *message = rig_->panel->findChild<QLabel *>(QStringLiteral("jogMessage"));
        QVERIFY(!rig_->jog->jog(hal::TurntableAxis::Rotation, +1));
        QVERIFY2(message->text().contains(QStringLiteral("refused")), qPrintable(message->text()));
        click("jogClearFault");
        QVERIFY2(message->text().isEmpty(), qPrintable(message->text()));
        QVERIFY(rig_->jog->jog(hal::TurntableAxis::Rotation, +1));
    }

    void stopAlsoEndsAMoveShortOfItsTarget()
    {
        QVERIFY(rig_->jog->moveTo({0.0, -10.0}));
        QVERIFY(!rig_->bench.turntable->waitUntilStopped(std::chrono::milliseconds(400)));
        click("jogStop");
        QVERIFY(settle());
        const hal::TurntableStatus status = rig_->bench.turntable->status();
        QVERIFY(!status.faulted);
        QVERIFY2(status.position.tilt_deg < -0.5 && status.position.tilt_deg > -9.5,
                 qPrintable(QString::number(status.position.tilt_deg)));
    }

    void aTargetOutsideTheLimitsIsRefusedAndNothingMoves()
    {
        auto *message = rig_->panel->findChild<QLabel *>(QStringLiteral("jogMessage"));
        QVERIFY(!rig_->jog->moveTo({45.0, 0.0}));
        QVERIFY2(message->text().contains(QStringLiteral("outside the soft limits")), qPrintable(message->text()));
        QVERIFY(!rig_->jog->moveTo({0.0, -30.5}));
        QVERIFY(!rig_->bench.turntable->status().moving);
        QVERIFY(settle());
        QVERIFY(std::abs(position().rotation_deg) < kReadbackTolDeg);
        QVERIFY(std::abs(position().tilt_deg) < kReadbackTolDeg);
        QCOMPARE(rig_->log->entries().back().level, ui::EventLog::Level::Warning);
        // A star placement off the detector is refused the same way.
        QVERIFY(!rig_->jog->starOnPixel(QPointF(-5.0, 100.0)));
        QVERIFY(message->text().contains(QStringLiteral("not on the")));
        QVERIFY(!rig_->jog->starOnChosenPixel());  // nothing chosen yet
    }

    void theLimitIndicatorTurnsRedOnASoftLimit()
    {
        auto *limit = rig_->panel->findChild<QLabel *>(QStringLiteral("jogLimit"));
        QTRY_VERIFY(limit->text().contains(QStringLiteral("clear")));
        QVERIFY(rig_->jog->moveTo({30.0, 0.0}));
        QVERIFY(settle());
        QTRY_VERIFY(limit->text().contains(QStringLiteral("rotation max")));
        QVERIFY(limit->styleSheet().contains(QStringLiteral("#c62828")));
    }

private:
    void chooseStep(int index)
    {
        rig_->panel->findChild<QComboBox *>(QStringLiteral("jogStep"))->setCurrentIndex(index);
        QCOMPARE(rig_->jog->stepIndex(), index);
    }
    void click(const char *name)
    {
        auto *button = rig_->panel->findChild<QPushButton *>(QString::fromLatin1(name));
        QVERIFY2(button, name);
        QVERIFY2(button->isVisible(), name);
        QTest::mouseClick(button, Qt::LeftButton);
    }
    // One notch of a mouse wheel over the jog wheel.
    static void turn(QwtWheel *wheel, int notches)
    {
        const QPointF centre(wheel->width() / 2.0, wheel->height() / 2.0);
        QWheelEvent event(centre, wheel->mapToGlobal(centre), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(wheel, &event);
    }
    // Lets the virtual clock run to the end of the move and the ringing after it.
    bool settle()
    {
        const bool stopped = rig_->bench.turntable->waitUntilStopped(std::chrono::seconds(30));
        rig_->bench.clock->sleepFor(0.5);
        return stopped;
    }
    hal::TurntablePosition position() const { return rig_->bench.turntable->status().position; }

    std::unique_ptr<JogRig> rig_;
};

QTEST_MAIN(JogPanelTest)
#include "jog_panel_test.moc"
