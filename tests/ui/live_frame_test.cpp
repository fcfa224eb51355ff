// The live view's processing on synthetic frames with known values: the readouts of the
// star (centroid, energy, peak, saturation), the spots, the zoom and its profiles, the
// preview reduction, and the documented levels and colours of each stretch.
#include "ui/liveview/display_stretch.h"
#include "ui/liveview/frame_preview.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/liveview/profile_plot.h"

#include <QImage>
#include <QLabel>
#include <QtTest>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>
#include <stdexcept>

using namespace starbench;
using namespace starbench::ui;

namespace {

constexpr std::uint16_t kBackgroundAdu = 100;

hal::Frame flatFrame(int width, int height)
{
    hal::Frame frame;
    frame.region = {0, 0, width, height};
    frame.pixels.assign(static_cast<std::size_t>(width * height), kBackgroundAdu);
    frame.sequence = 7;
    return frame;
}

void setSignal(hal::Frame &frame, int x, int y, int signal_adu)
{
    frame.pixels[static_cast<std::size_t>(y * frame.region.width + x)] =
        static_cast<std::uint16_t>(kBackgroundAdu + signal_adu);
}

// A 3 x 3 spot around (x, y): signals 100 300 100 / 300 1000 600 / 100 300 100 ADU, so
// energy 2900 ADU, peak 1000 ADU, centroid (x + 300 / 2900, y).
void addSpot(hal::Frame &frame, int x, int y, int centre_adu = 1000)
{
    const int spot_adu[3][3] = {{100, 300, 100}, {300, centre_adu, 600}, {100, 300, 100}};
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            setSignal(frame, x + dx, y + dy, spot_adu[dy + 1][dx + 1]);
}

} // namespace

class LiveFrameTest : public QObject {
    Q_OBJECT

private slots:
    void readoutsOfAKnownSpot()
    {
        hal::Frame frame = flatFrame(64, 64);
        addSpot(frame, 30, 20);
        const LiveFrame live = processFrame(frame);
        QVERIFY(live.spot.has_value());
        QCOMPARE(live.spots.size(), std::size_t(1));
        QVERIFY2(std::abs(live.spot->x_px - (30.0 + 300.0 / 2900.0)) < 1e-9, qPrintable(QString::number(live.spot->x_px, 'f', 6)));
        QVERIFY(std::abs(live.spot->y_px - 20.0) < 1e-9);
        QVERIFY2(std::abs(live.spot->energy_adu - 2900.0) < 1e-6, qPrintable(QString::number(live.spot->energy_adu)));
        QVERIFY(std::abs(live.spot->peak_adu - 1000.0) < 1e-6);
        QVERIFY(live.spot->snr > 10.0);
        QVERIFY(!live.spot->saturated);
        QCOMPARE(live.sequence, std::uint64_t(7));
        QCOMPARE(live.background_adu, double(kBackgroundAdu));
    }

    void zoomAndProfilesFollowTheStar()
    {
        hal::Frame frame = flatFrame(64, 64);
        addSpot(frame, 30, 20);
        LiveOptions options;
        options.zoom_window_px = 11;
        const LiveFrame live = processFrame(frame, options);
        QCOMPARE(live.zoom_region.x, 25);
        QCOMPARE(live.zoom_region.y, 15);
        QCOMPARE(live.zoom.width(), 11);
        QCOMPARE(live.x_profile_adu.size(), std::size_t(11));
        QCOMPARE(live.y_profile_adu.size(), std::size_t(11));
        // Row 20 through the centroid: ..., 400, 1100, 700, ... at columns 29, 30, 31.
        QCOMPARE(live.x_profile_adu[4], 400.0);
        QCOMPARE(live.x_profile_adu[5], 1100.0);
        QCOMPARE(live.x_profile_adu[6], 700.0);
        QCOMPARE(live.x_profile_adu[0], double(kBackgroundAdu));
        // Column 30: 400, 1100, 400 at rows 19, 20, 21.
        QCOMPARE(live.y_profile_adu[4], 400.0);
        QCOMPARE(live.y_profile_adu[5], 1100.0);
        QCOMPARE(live.y_profile_adu[6], 400.0);
    }

    void saturationIsJudgedAtTheSensorsLevel()
    {
        hal::Frame frame = flatFrame(64, 64);
        addSpot(frame, 30, 20, 4095 - kBackgroundAdu);  // the centre pixel reads 4095
        LiveOptions options;
        options.saturation_adu = 4095;
        QVERIFY(processFrame(frame, options).spot->saturated);
        options.saturation_adu = 4096;
        QVERIFY(!processFrame(frame, options).spot->saturated);
    }

    void everySpotIsDetectedBrightestFirst()
    {
        hal::Frame frame = flatFrame(96, 64);
        addSpot(frame, 70, 40, 500);
        addSpot(frame, 20, 15, 2000);
        const LiveFrame live = processFrame(frame);
        QCOMPARE(live.spots.size(), std::size_t(2));
        QVERIFY(std::abs(live.spots[0].y_px - 15.0) < 1e-9);
        QVERIFY(std::abs(live.spots[1].y_px - 40.0) < 1e-9);
        QVERIFY(std::abs(live.spot->x_px - live.spots[0].x_px) < 1e-12);
    }

    void noStarGivesNoSpotButAZoom()
    {
        hal::Frame frame = flatFrame(64, 64);
        const LiveFrame live = processFrame(frame);
        QVERIFY(!live.spot.has_value());
        QVERIFY(live.spots.empty());
        QVERIFY(!live.zoom.isNull());
        QVERIFY(!live.preview.isNull());
    }

    void previewKeepsEachBlocksMaximum()
    {
        hal::Frame frame = flatFrame(64, 64);
        addSpot(frame, 30, 20);
        LiveOptions options;
        options.preview_max_px = 16;
        options.stretch = Stretch::Linear;
        const LiveFrame live = processFrame(frame, options);
        QCOMPARE(live.preview_factor, 4);
        QCOMPARE(live.preview.size(), QSize(16, 16));
        // Detector pixel (30, 20) lies in preview pixel (7, 5): the frame's highest value.
        QCOMPARE(live.preview.pixel(7, 5), qRgb(255, 255, 255));
        QCOMPARE(live.preview.pixel(0, 0), qRgb(0, 0, 0));
        // Preview pixel (6, 5) covers columns 24..27: background only.
        QCOMPARE(live.preview.pixel(6, 5), qRgb(0, 0, 0));
        // Clicking the centre of preview pixel (7, 5) names detector pixel (29.5, 21.5).
        const QPointF detector = LiveViewWidget::detectorPixelOf(live, QPointF(7, 5));
        QCOMPARE(detector, QPointF(29.5, 21.5));
        const QPointF back = LiveViewWidget::previewPointOf(live, detector.x(), detector.y());
        QCOMPARE(back, QPointF(7, 5));
    }

    void stretchLevelsAreTheDocumentedOnes()
    {
        // lo 100, hi 1100: span 1000.
        QCOMPARE(stretchLevel(Stretch::Linear, 100, 100, 1100), 0);
        QCOMPARE(stretchLevel(Stretch::Linear, 355, 100, 1100), 65);     // 255 * 255 / 1000 = 65.0
        QCOMPARE(stretchLevel(Stretch::Linear, 1100, 100, 1100), 255);
        QCOMPARE(stretchLevel(Stretch::Log, 101, 100, 1100), 26);        // 255 ln 2 / ln 1001 = 25.58
        QCOMPARE(stretchLevel(Stretch::Log, 164, 100, 1100), 154);       // 255 ln 65 / ln 1001 = 154.08
        QCOMPARE(stretchLevel(Stretch::Log, 355, 100, 1100), 205);       // 255 ln 256 / ln 1001 = 204.67
        QCOMPARE(stretchLevel(Stretch::Log, 1100, 100, 1100), 255);
        // A flat image (span 0) is all level 0, never a division by zero.
        QCOMPARE(stretchLevel(Stretch::Log, 100, 100, 100), 0);
    }

    void falseColourIsTheHotMap()
    {
        QCOMPARE(falseColour(0), qRgb(0, 0, 0));
        QCOMPARE(falseColour(26), qRgb(78, 0, 0));
        QCOMPARE(falseColour(85), qRgb(255, 0, 0));
        QCOMPARE(falseColour(154), qRgb(255, 207, 0));
        QCOMPARE(falseColour(170), qRgb(255, 255, 0));
        QCOMPARE(falseColour(205), qRgb(255, 255, 105));
        QCOMPARE(falseColour(255), qRgb(255, 255, 255));
    }

    void stretchedImagesCarryTheLevels()
    {
        const std::uint16_t values[] = {100, 101, 164, 355, 1100};
        DisplayStretcher stretcher;
        const QImage linear = stretcher.stretch(values, 5, 1, Stretch::Linear);
        QCOMPARE(linear.format(), QImage::Format_RGB32);
        QCOMPARE(linear.pixel(3, 0), qRgb(65, 65, 65));
        QCOMPARE(linear.pixel(4, 0), qRgb(255, 255, 255));
        const QImage log = stretcher.stretch(values, 5, 1, Stretch::Log);
        QCOMPARE(log.pixel(1, 0), qRgb(26, 26, 26));
        QCOMPARE(log.pixel(2, 0), qRgb(154, 154, 154));
        const QImage colour = stretcher.stretch(values, 5, 1, Stretch::FalseColour);
        QCOMPARE(colour.pixel(0, 0), qRgb(0, 0, 0));
        QCOMPARE(colour.pixel(1, 0), qRgb(78, 0, 0));
        QCOMPARE(colour.pixel(2, 0), qRgb(255, 207, 0));
        QCOMPARE(colour.pixel(3, 0), qRgb(255, 255, 105));
        QCOMPARE(colour.pixel(4, 0), qRgb(255, 255, 255));
        // The same stretcher, back to linear: the table follows the stretch.
        QCOMPARE(stretcher.stretch(values, 5, 1, Stretch::Linear).pixel(3, 0), qRgb(65, 65, 65));
    }

    void theWidgetShowsTheReadoutsAndSaturationInRed()
    {
        hal::Frame frame = flatFrame(64, 64);
        addSpot(frame, 30, 20, 4095 - kBackgroundAdu);
        LiveOptions options;
        options.saturation_adu = 4095;
        LiveViewWidget view;
        view.showFrame(processFrame(frame, options));
        auto *readout = view.findChild<QLabel *>(QStringLiteral("liveReadout"));
        auto *saturation = view.findChild<QLabel *>(QStringLiteral("liveSaturation"));
        QVERIFY(readout && saturation);
        // x = 30 + 300 / 5895 to three decimals; energy 1900 + 3995 = 5895 ADU; peak 3995 ADU.
        QVERIFY2(readout->text().contains(QStringLiteral("30.051 px")), qPrintable(readout->text()));
        QVERIFY(readout->text().contains(QStringLiteral("20.000 px")));
        QVERIFY(readout->text().contains(QStringLiteral("5895 ADU")));
        QVERIFY(readout->text().contains(QStringLiteral("3995 ADU")));
        QCOMPARE(saturation->text(), QStringLiteral("SATURATED"));
        QVERIFY(saturation->styleSheet().contains(QStringLiteral("#c62828")));
        options.saturation_adu = 65535;
        view.showFrame(processFrame(frame, options));
        QCOMPARE(saturation->text(), QStringLiteral("not saturated"));
        QVERIFY(!saturation->styleSheet().contains(QStringLiteral("#c62828")));
        QCOMPARE(view.framesShown(), std::uint64_t(2));
    }

    // Pixel centres at integers: a lone bright pixel at column 1023 is drawn, on the plot,
    // over 1022.5..1023.5 (found by rendering the plot, not by reading its samples).
    void theProfileStepSitsOnItsPixel()
    {
        ui::ProfilePlot plot(QStringLiteral("X profile"), QColor(200, 60, 40));
        plot.resize(480, 220);
        plot.setAxisScale(QwtAxis::XBottom, 1019.0, 1027.0);
        plot.showProfile(1020, {0, 0, 0, 100, 0, 0, 0}, std::nullopt);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.replot();
        const QImage image = plot.canvas()->grab().toImage();
        const auto isCurve = [&image](int x, int y) {
            const QColor c = image.pixelColor(x, y);
            return c.red() > 150 && c.green() < 120 && c.blue() < 110;
        };
        int top = -1;
        for (int y = 0; y < image.height() && top < 0; ++y)
            for (int x = 0; x < image.width(); ++x)
                if (isCurve(x, y)) {
                    top = y;
                    break;
                }
        QVERIFY(top >= 0);
        int left = image.width();
        int right = -1;
        for (int dy = 0; dy < 2; ++dy)  // the 1.5 px pen: the plateau's two rows
            for (int x = 0; x < image.width(); ++x)
                if (isCurve(x, top + dy)) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                }
        const QwtScaleMap map = plot.canvasMap(QwtAxis::XBottom);
        const double expected_left = map.transform(1022.5);
        const double expected_right = map.transform(1023.5);
        QVERIFY2(std::abs(left - expected_left) <= 2.0 && std::abs(right - expected_right) <= 2.0,
                 qPrintable(QStringLiteral("plateau %1..%2 px, expected %3..%4 px (one pixel of the scale is %5 px)")
                                .arg(left)
                                .arg(right)
                                .arg(expected_left, 0, 'f', 1)
                                .arg(expected_right, 0, 'f', 1)
                                .arg(expected_right - expected_left, 0, 'f', 1)));
    }

    void badOptionsAndFramesAreRefusedByName()
    {
        hal::Frame frame = flatFrame(64, 64);
        LiveOptions options;
        options.zoom_window_px = 20;
        try {
            processFrame(frame, options);
            QFAIL("an even zoom window was accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("zoom_window_px")), e.what());
        }
        frame.pixels.pop_back();
        try {
            processFrame(frame);
            QFAIL("a frame with a pixel missing was accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("64 x 64")), e.what());
        }
    }
};

QTEST_MAIN(LiveFrameTest)
#include "live_frame_test.moc"
