// The capture view's logic without a window: the histogram statistics and the
// auto-stretch of a frame whose values are known, the stretch through black and white
// points, the full view's zoom and pan mapping (pixel centres at integers), and the RMS
// of a centroid trace.
#include "ui/liveview/display_levels.h"
#include "ui/liveview/display_stretch.h"
#include "ui/liveview/frame_preview.h"
#include "ui/liveview/view_transform.h"
#include "ui/plots/centroid_stats.h"

#include <QtTest>
#include <cmath>

using namespace starbench;
using namespace starbench::ui;

namespace {

// 100 x 100: by column c % 10 the background is 1000 (0-3), 1010 (4, 5), 990 (6, 7),
// 1020 (8) or 980 (9); one star pixel of 30000 at (55, 55). So median 1000, MAD 10.
hal::Frame knownFrame()
{
    hal::Frame frame;
    frame.region = {0, 0, 100, 100};
    frame.pixels.resize(10000);
    constexpr std::uint16_t kByColumn[10] = {1000, 1000, 1000, 1000, 1010, 1010, 990, 990, 1020, 980};
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c)
            frame.pixels[static_cast<std::size_t>(r * 100 + c)] = kByColumn[c % 10];
    frame.pixels[55 * 100 + 55] = 30000;
    return frame;
}

} // namespace

class CaptureLogicTest : public QObject {
    Q_OBJECT

private slots:
    void histogramGivesMedianAndMadOfAKnownFrame()
    {
        const hal::Frame frame = knownFrame();
        std::vector<std::uint32_t> scratch;
        const FrameHistogram h = histogramOf(frame.pixels.data(), 100, 100, 1, 0, scratch);
        QCOMPARE(h.samples, std::uint64_t(10000));
        QCOMPARE(h.median_adu, std::uint16_t(1000));
        QCOMPARE(h.mad_adu, 10.0);
        QCOMPARE(h.lo_adu, std::uint16_t(980));
        QCOMPARE(h.hi_adu, std::uint16_t(30000));
        std::uint64_t counted = 0;
        for (std::uint32_t c : h.counts)
            counted += c;
        QCOMPARE(counted, std::uint64_t(10000));
        QCOMPARE(h.counts.back(), std::uint32_t(1));  // the star, alone in the top bin
        // Sampled every 2nd pixel of every 2nd row: columns 0, 2, 4, 6, 8 -> 1000, 1000, 1010, 990, 1020.
        const FrameHistogram sampled = histogramOf(frame.pixels.data(), 100, 100, 2, 30000, scratch);
        QCOMPARE(sampled.samples, std::uint64_t(2500));
        QCOMPARE(sampled.median_adu, std::uint16_t(1000));
        QCOMPARE(sampled.hi_adu, std::uint16_t(30000));  // the given frame maximum
    }

    void autoStretchIsMedianMinusTwoSigmaToMedianPlusKSigma()
    {
        const hal::Frame frame = knownFrame();
        std::vector<std::uint32_t> scratch;
        const FrameHistogram h = histogramOf(frame.pixels.data(), 100, 100, 1, 0, scratch);
        // sigma = 1.4826 * 10 = 14.826: black = 1000 - 29.652 -> 970, white = 1000 + 148.26 -> 1148.
        const DisplayLevels levels = autoStretch(h, 10.0);
        QCOMPARE(levels.black_adu, std::uint16_t(970));
        QCOMPARE(levels.white_adu, std::uint16_t(1148));
        const DisplayLevels wide = autoStretch(h, 100.0);
        QCOMPARE(wide.white_adu, std::uint16_t(2483));  // 1000 + 1482.6

        LevelsChoice manual;
        manual.mode = LevelsMode::Manual;
        manual.black_adu = 2000;
        manual.white_adu = 1000;  // below black: white is lifted to black + 1
        const DisplayLevels m = levelsFor(manual, h, 980, 30000);
        QCOMPARE(m.black_adu, std::uint16_t(2000));
        QCOMPARE(m.white_adu, std::uint16_t(2001));
        const DisplayLevels full = levelsFor(LevelsChoice{}, h, 980, 30000);
        QCOMPARE(full.black_adu, std::uint16_t(980));
        QCOMPARE(full.white_adu, std::uint16_t(30000));
    }

    void blackAndWhitePointsSetTheDisplayLevels()
    {
        const std::uint16_t values[] = {960, 1059, 30000, 970};
        DisplayStretcher stretcher;
        const QImage linear = stretcher.stretch(values, 4, 1, Stretch::Linear, DisplayLevels{970, 1148});
        QCOMPARE(qRed(linear.pixel(0, 0)), 0);     // below black
        QCOMPARE(qRed(linear.pixel(1, 0)), 128);   // 255 * 89 / 178 = 127.5, rounded half up
        QCOMPARE(qRed(linear.pixel(2, 0)), 255);   // above white
        QCOMPARE(qRed(linear.pixel(3, 0)), 0);
        // Without levels the image's own range, as before: 1059 of 960..30000.
        const QImage own = stretcher.stretch(values, 4, 1, Stretch::Linear);
        QCOMPARE(qRed(own.pixel(1, 0)), stretchLevel(Stretch::Linear, 1059, 960, 30000));
        QCOMPARE(qRed(own.pixel(1, 0)), 1);

        // processFrame applies the auto-stretch to the preview: the background (1000) sits
        // 2 sigma above black, level 255 * 30 / 178 = 43 in linear.
        LiveOptions options;
        options.stretch = Stretch::Linear;
        options.levels.mode = LevelsMode::Auto;
        options.levels.auto_k = 10.0;
        hal::Frame frame = knownFrame();
        const LiveFrame live = processFrame(frame, options);
        QCOMPARE(live.levels.black_adu, std::uint16_t(970));
        QCOMPARE(live.levels.white_adu, std::uint16_t(1148));
        QCOMPARE(live.preview_factor, 1);
        QCOMPARE(qRed(live.preview.pixel(0, 0)), 43);
        QCOMPARE(qRed(live.preview.pixel(55, 55)), 255);
    }

    void viewTransformKeepsPixelCentresAtIntegers()
    {
        ViewTransform t;
        t.fit(QSizeF(600, 400), QRect(0, 0, 2048, 2048));
        QCOMPARE(t.scale(), 400.0 / 2048.0);
        // The detector's outer edges (-0.5 and 2047.5) touch the widget's, centred across.
        QCOMPARE(t.widgetOf(QPointF(-0.5, -0.5)), QPointF(100, 0));
        QCOMPARE(t.widgetOf(QPointF(2047.5, 2047.5)), QPointF(500, 400));

        // Zooming about a point keeps the detector point under it.
        const QPointF anchor(321.0, 123.0);
        const QPointF under = t.detectorOf(anchor);
        t.zoomAbout(16.0, anchor);
        QCOMPARE(t.scale(), 16.0 * 400.0 / 2048.0);
        QVERIFY(std::abs(t.detectorOf(anchor).x() - under.x()) < 1e-9);
        QVERIFY(std::abs(t.detectorOf(anchor).y() - under.y()) < 1e-9);

        // At 1:1 with pixel 1023 centred in the widget, pixel 1023 spans 299.5..300.5.
        t.setScaleAbout(1.0, QPointF(300, 200));
        t.panBy(QPointF(300, 200) - t.widgetOf(QPointF(1023, 1023)));
        QCOMPARE(t.widgetOf(QPointF(1023, 1023)), QPointF(300, 200));
        QCOMPARE(t.widgetRectOfPixels(QRectF(1023, 1023, 1, 1)), QRectF(299.5, 199.5, 1, 1));
        const QRect visible = t.visiblePixels(QSizeF(600, 400), QRect(0, 0, 2048, 2048));
        QCOMPARE(visible.width(), 601);  // 300 either side of the centre pixel's half
        QCOMPARE(visible.height(), 401);
        QCOMPARE(visible.left(), 723);
        // Round trip at any scale.
        t.zoomAbout(3.7, QPointF(10, 390));
        const QPointF p(1500.25, 600.75);
        QVERIFY(std::hypot(t.detectorOf(t.widgetOf(p)).x() - p.x(), t.detectorOf(t.widgetOf(p)).y() - p.y()) < 1e-9);
        // Panning is in widget pixels.
        const QPointF before = t.widgetOf(p);
        t.panBy(QPointF(5, -7));
        QCOMPARE(t.widgetOf(p), before + QPointF(5, -7));
    }

    void centroidRmsIsAboutTheMeans()
    {
        const CentroidRms r = centroidRms({1, -1, 1, -1}, {0, 0, 2, 2});
        QCOMPARE(r.points, 4);
        QCOMPARE(r.x, 1.0);
        QCOMPARE(r.y, 1.0);
        QCOMPARE(r.total, std::sqrt(2.0));
        QCOMPARE(centroidRms({5}, {5}).total, 0.0);
    }
};

QTEST_MAIN(CaptureLogicTest)
#include "capture_logic_test.moc"
