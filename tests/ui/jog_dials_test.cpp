// The jog panel's dials and knobs on a simulated bench with the virtual clock, built as the
// application builds it: each axis's dial shows the turntable's position after a jog, and
// a target set with the knob drives through the JogController: beyond the soft limits it
// is refused with the controller's message and nothing moves; within them the table goes there;
// a target nobody edited follows the readback, so a go-to leaves that axis where it is.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/log/event_log.h"

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <QWheelEvent>
#include <qwt_counter.h>
#include <qwt_dial.h>
#include <qwt_knob.h>

#include "jog_rig.h"

using namespace starbench;

namespace {
constexpr double kReadbackTolDeg = 1e-4; // 0.36": the simulated table's jitter is 0.1" RMS
// The dial is unaligned: its value is the readback the controller polled, to double precision
// (each readback differs from the next by the table's jitter, within kReadbackTolDeg).
constexpr double kDialResolutionDeg = 1e-9;
} // namespace

class JogDialsTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        rig_ = std::make_unique<JogRig>(6);
        QVERIFY(QTest::qWaitForWindowExposed(rig_->panel.get()));
    }
    void cleanup() { rig_.reset(); }

    void theDialsShowTheTablesPositionAfterAJog()
    {
        auto *rotation = dial("jogDialRotation");
        auto *tilt = dial("jogDialTilt");
        QVERIFY(rotation->isReadOnly());
        rig_->panel->findChild<QComboBox *>(QStringLiteral("jogStep"))->setCurrentIndex(3); // 1 deg
        click("jogPlusRotation");
        click("jogPlusRotation");
        click("jogMinusTilt");
        QVERIFY(settle());
        waitForPoll();
        // The needle is the readback the controller polled, and that is the table's position.
        const hal::TurntablePosition polled = rig_->jog->status().position;
        QVERIFY2(std::abs(rotation->value() - polled.rotation_deg) < kDialResolutionDeg,
                 qPrintable(QStringLiteral("%1 vs %2")
                                .arg(rotation->value(), 0, 'f', 9)
                                .arg(polled.rotation_deg, 0, 'f', 9)));
        QVERIFY(std::abs(tilt->value() - polled.tilt_deg) < kDialResolutionDeg);
        const hal::TurntablePosition table = rig_->bench.turntable->status().position;
        QVERIFY(std::abs(rotation->value() - table.rotation_deg) < kReadbackTolDeg);
        QVERIFY(std::abs(tilt->value() - table.tilt_deg) < kReadbackTolDeg);
        QVERIFY(std::abs(rotation->value() - 2.0) < kReadbackTolDeg);
        QVERIFY(std::abs(tilt->value() + 1.0) < kReadbackTolDeg);
        // The dial's scale covers both soft limits.
        QVERIFY(rotation->lowerBound() < rig_->jog->limits().rotation_min_deg);
        QVERIFY(rotation->upperBound() > rig_->jog->limits().rotation_max_deg);
    }

    void aKnobTargetOutsideTheLimitsIsRefused()
    {
        auto *knob = rig_->panel->findChild<QwtKnob *>(QStringLiteral("jogKnobRotation"));
        auto *counter = rig_->panel->findChild<QwtCounter *>(QStringLiteral("jogTargetRotation"));
        QVERIFY(knob && counter);
        QVERIFY(knob->upperBound() > rig_->jog->limits().rotation_max_deg);
        knob->setValue(36.5);             // as turning it there does
        QCOMPARE(counter->value(), 36.5); // knob and counter are one target
        QVERIFY(counter->styleSheet().contains(QStringLiteral("#c62828")));
        click("jogGoTo");
        auto *message = rig_->panel->findChild<QLabel *>(QStringLiteral("jogMessage"));
        QVERIFY2(message->text().contains(QStringLiteral("outside the soft limits (rotation -30..30°")),
                 qPrintable(message->text()));
        QCOMPARE(rig_->log->entries().back().level, ui::EventLog::Level::Warning);
        QVERIFY(!rig_->bench.turntable->status().moving);
        QVERIFY(settle());
        QVERIFY(std::abs(rig_->bench.turntable->status().position.rotation_deg) < kReadbackTolDeg);
    }

    void aKnobTurnedWithinTheLimitsGoesThere()
    {
        auto *knob = rig_->panel->findChild<QwtKnob *>(QStringLiteral("jogKnobTilt"));
        auto *counter = rig_->panel->findChild<QwtCounter *>(QStringLiteral("jogTargetTilt"));
        // Three notches of the mouse wheel: 0.1 deg each.
        for (int i = 0; i < 3; ++i) {
            const QPointF centre(knob->width() / 2.0, knob->height() / 2.0);
            QWheelEvent event(centre, knob->mapToGlobal(centre), QPoint(), QPoint(0, -120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(knob, &event);
        }
        QVERIFY2(std::abs(std::abs(knob->value()) - 0.3) < 1e-9, qPrintable(QString::number(knob->value())));
        QCOMPARE(counter->value(), knob->value());
        QVERIFY(counter->styleSheet().isEmpty());
        counter->setValue(-1.25); // the counter moves the knob too
        QCOMPARE(knob->value(), -1.25);
        click("jogGoTo");
        QVERIFY(settle());
        QVERIFY(std::abs(rig_->bench.turntable->status().position.tilt_deg + 1.25) < kReadbackTolDeg);
        waitForPoll();
        QVERIFY(std::abs(dial("jogDialTilt")->value() - rig_->jog->status().position.tilt_deg) <
                kDialResolutionDeg);
        QVERIFY(std::abs(dial("jogDialTilt")->value() + 1.25) < kReadbackTolDeg);
    }

    // The target fields follow the readback until edited: "Go to targets" after a tilt jog
    // and a new rotation target leaves the tilt where the jog put it, not at a stale 0.
    void goToTargetsLeavesAnUntouchedAxisWhereItIs()
    {
        rig_->panel->findChild<QComboBox *>(QStringLiteral("jogStep"))->setCurrentIndex(3); // 1 deg
        click("jogPlusTilt");
        QVERIFY(settle());
        waitForPoll();
        auto *tilt_target = rig_->panel->findChild<QwtCounter *>(QStringLiteral("jogTargetTilt"));
        QVERIFY(std::abs(tilt_target->value() - rig_->jog->status().position.tilt_deg) < kDialResolutionDeg);
        rig_->panel->findChild<QwtCounter *>(QStringLiteral("jogTargetRotation"))->setValue(2.0);
        click("jogGoTo");
        QVERIFY(settle());
        const hal::TurntablePosition p = rig_->bench.turntable->status().position;
        QVERIFY2(std::abs(p.rotation_deg - 2.0) < kReadbackTolDeg, qPrintable(QString::number(p.rotation_deg)));
        QVERIFY2(std::abs(p.tilt_deg - 1.0) < kReadbackTolDeg, qPrintable(QString::number(p.tilt_deg)));
    }

private:
    QwtDial *dial(const char *name)
    {
        auto *found = rig_->panel->findChild<QwtDial *>(QString::fromLatin1(name));
        if (!found)
            qFatal("no dial %s", name);
        return found;
    }
    void click(const char *name)
    {
        auto *button = rig_->panel->findChild<QPushButton *>(QString::fromLatin1(name));
        QVERIFY2(button, name);
        QTest::mouseClick(button, Qt::LeftButton);
    }
    // The controller polls the table at 20 Hz; the dials show each poll.
    void waitForPoll()
    {
        QSignalSpy polled(rig_->jog.get(), &ui::JogController::statusChanged);
        QVERIFY(polled.wait(2000));
    }
    // Lets the virtual clock run to the end of the move and the ringing after it.
    bool settle()
    {
        const bool stopped = rig_->bench.turntable->waitUntilStopped(std::chrono::seconds(30));
        rig_->bench.clock->sleepFor(0.5);
        return stopped;
    }

    std::unique_ptr<JogRig> rig_;
};

QTEST_MAIN(JogDialsTest)
#include "jog_dials_test.moc"
