// The live view's acquisition through a real GigE Vision stack: LiveAcquisition on the
// genicam backend, the camera an in-process ArvGvFakeCamera rendering a star. The frames
// it processes show the spot where the fake put the star, and follow it when it moves.
#include "genicam_fake.h"
#include "hal/camera/genicam_star_sensor.h"
#include "ui/liveview/live_acquisition.h"

#include <QtTest>
#include <memory>
#include <vector>

using namespace starbench;

namespace {

hal::GenicamConfig liveConfig(const std::string &serial) { return test::starFakeConfig(serial); }

} // namespace

class GenicamLiveTest : public QObject {
    Q_OBJECT

private slots:
    void processedFramesShowTheSpotWhereTheFakeStarIs()
    {
        test::StarFakeCamera camera(test::fakeSerial("L"), test::FakeStar{140.6, 90.3, 2.0e6});
        const auto clock = std::make_shared<test::WallClock>();
        const auto sensor = hal::openGenicamSensor(liveConfig(camera.serial()), clock);
        ui::LiveAcquisition acquisition(*sensor);
        QCOMPARE(acquisition.options().gain_e_per_adu, 1.0);
        QCOMPARE(acquisition.options().saturation_adu, std::uint16_t(65535));
        std::vector<ui::LiveFrame> frames;
        connect(&acquisition, &ui::LiveAcquisition::frameReady, this,
                [&](const ui::LiveFrame &frame) { frames.push_back(frame); });
        acquisition.start();
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 8, 20000);
        for (const ui::LiveFrame &f : frames) {
            QVERIFY2(f.error.isEmpty(), qPrintable(f.error));
            QCOMPARE(f.detector.width, 256);
            QVERIFY2(f.spot.has_value(), "a processed frame without the star");
            QVERIFY2(std::abs(f.spot->x_px - 140.6) < 0.1, qPrintable(QString::number(f.spot->x_px, 'f', 3)));
            QVERIFY2(std::abs(f.spot->y_px - 90.3) < 0.1, qPrintable(QString::number(f.spot->y_px, 'f', 3)));
            QVERIFY(!f.preview.isNull());
        }

        // The star moves: the live view follows it within a few frames.
        camera.setStar({60.4, 201.7, 2.0e6});
        const auto at_new_place = [&] {
            return !frames.empty() && frames.back().spot && std::abs(frames.back().spot->x_px - 60.4) < 0.1
                   && std::abs(frames.back().spot->y_px - 201.7) < 0.1;
        };
        QTRY_VERIFY_WITH_TIMEOUT(at_new_place(), 20000);
        acquisition.stop();
        QVERIFY(sensor->linkStatus().frames_good >= frames.size());
    }
};

QTEST_MAIN(GenicamLiveTest)
#include "genicam_live_test.moc"
