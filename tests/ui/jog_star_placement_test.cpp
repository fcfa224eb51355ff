// "Put the star on the principal point" and "on this pixel" on a simulated bench with the
// virtual clock: after the move, the centroid of a captured frame is within 0.5 px of the
// pixel asked for; the pixel comes from a click on the live view's full frame.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/liveview/frame_preview.h"
#include "ui/liveview/frame_canvas.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/log/event_log.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include "jog_rig.h"

using namespace starbench;

class JogStarPlacementTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        rig_ = std::make_unique<JogRig>(11);
        QVERIFY(QTest::qWaitForWindowExposed(rig_->panel.get()));
        options_.saturation_adu = rig_->bench.star_sensor->info().saturation_adu;
    }
    void cleanup() { rig_.reset(); }

    void starGoesOnThePrincipalPoint()
    {
        // Start well away from it.
        QVERIFY(rig_->jog->moveTo({1.3, -0.8}));
        settle();
        const ui::LiveFrame away = capture();
        QVERIFY(away.spot.has_value());
        QVERIFY(std::abs(away.spot->x_px - 1023.5) > 100.0);

        const auto principal = rig_->jog->principalPointPx();
        QVERIFY(principal.has_value());
        QCOMPARE(*principal, QPointF(1023.5, 1023.5));
        QTest::mouseClick(rig_->panel->findChild<QPushButton *>(QStringLiteral("jogStarOnPrincipal")), Qt::LeftButton);
        settle();
        const ui::LiveFrame there = capture();
        QVERIFY(there.spot.has_value());
        QVERIFY2(std::hypot(there.spot->x_px - 1023.5, there.spot->y_px - 1023.5) < 0.5,
                 qPrintable(QStringLiteral("(%1, %2)").arg(there.spot->x_px).arg(there.spot->y_px)));
    }

    void starGoesOnTheClickedPixel()
    {
        ui::LiveViewWidget view;
        view.resize(900, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        connect(&view, &ui::LiveViewWidget::pixelClicked, rig_->jog.get(), &ui::JogController::setChosenPixel);
        QSignalSpy clicked(&view, &ui::LiveViewWidget::pixelClicked);
        const ui::LiveFrame first = capture();
        view.showFrame(first);

        // Click where detector pixel (1500, 600) is shown.
        auto *canvas = view.findChild<ui::FrameCanvas *>(QStringLiteral("liveFullFrame"));
        QVERIFY(canvas);
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, canvas->widgetPointOf(QPointF(1500.0, 600.0)).toPoint());
        QCOMPARE(clicked.count(), 1);
        const QPointF chosen = clicked.at(0).at(0).toPointF();
        // The click lands within one widget pixel, a few detector pixels at this zoom.
        QVERIFY2(std::abs(chosen.x() - 1500.0) < 4.0 && std::abs(chosen.y() - 600.0) < 4.0,
                 qPrintable(QStringLiteral("(%1, %2)").arg(chosen.x()).arg(chosen.y())));
        QVERIFY(rig_->jog->chosenPixel().has_value());

        QTest::mouseClick(rig_->panel->findChild<QPushButton *>(QStringLiteral("jogStarOnPixel")), Qt::LeftButton);
        settle();
        const ui::LiveFrame there = capture();
        QVERIFY(there.spot.has_value());
        QVERIFY2(std::hypot(there.spot->x_px - chosen.x(), there.spot->y_px - chosen.y()) < 0.5,
                 qPrintable(QStringLiteral("(%1, %2) for (%3, %4)")
                                .arg(there.spot->x_px).arg(there.spot->y_px).arg(chosen.x()).arg(chosen.y())));
    }

private:
    void settle()
    {
        QVERIFY(rig_->bench.turntable->waitUntilStopped(std::chrono::seconds(30)));
        rig_->bench.clock->sleepFor(0.5);
    }
    ui::LiveFrame capture() { return ui::processFrame(rig_->bench.star_sensor->captureFull(), options_); }

    std::unique_ptr<JogRig> rig_;
    ui::LiveOptions options_;
};

QTEST_MAIN(JogStarPlacementTest)
#include "jog_star_placement_test.moc"
