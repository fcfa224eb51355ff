#include "ui/plots/centroid_plot.h"
#include "ui/plots/plot_interaction.h"
#include "ui/plots/trace_gaps.h"

#include <QImage>
#include <QTest>
#include <cmath>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>

using namespace starbench::ui;

// The live centroid trace keeps its last 600 points about their reference, restarts when
// the star moves, and redraws later instead of at every point; a zoom or pan holds while
// points keep coming, and a reset returns to autoscale.
class CentroidPlotTest : public QObject {
    Q_OBJECT
private slots:
    void aBurstOfPointsIsDrawnOnceAfterwards()
    {
        CentroidPlot plot;
        plot.show();
        for (int i = 0; i < 5000; ++i)
            plot.addCentroid(0.01 * i, 100.0 + 0.001 * (i % 7), 200.0 - 0.001 * (i % 5));
        QCOMPARE(plot.sampleCount(), 600);
        QCOMPARE(plot.shownCount(), 0);  // nothing drawn while the burst came in
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 600, 2000);
    }

    void aZoomHoldsWhileNewPointsArriveAndResetAutoscales()
    {
        CentroidPlot plot;
        plot.resize(640, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        addPoints(plot, 0, 100);  // 0 .. 9.9 s
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 100, 2000);
        QVERIFY2(xUpper(plot) >= 9.9, qPrintable(QString::number(xUpper(plot))));  // autoscaled
        QVERIFY(!plot.view().isHeld());

        plot.view().zoomer().zoom(QRectF(2.0, -0.005, 3.0, 0.01));  // a dragged rectangle
        QVERIFY(plot.view().isHeld());
        addPoints(plot, 100, 300);  // up to 29.9 s
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 300, 2000);
        QTest::qWait(120);  // past the next throttled redraw
        QCOMPARE(xLower(plot), 2.0);
        QCOMPARE(xUpper(plot), 5.0);
        QCOMPARE(plot.axisScaleDiv(QwtAxis::YLeft).lowerBound(), -0.005);

        plot.view().zoomer().zoom(0);  // Ctrl + right button
        QVERIFY(!plot.view().isHeld());
        QVERIFY2(xUpper(plot) >= 29.9, qPrintable(QString::number(xUpper(plot))));
        addPoints(plot, 300, 400);  // autoscale follows again
        QTRY_VERIFY_WITH_TIMEOUT(xUpper(plot) >= 39.9, 2000);
        QVERIFY(xLower(plot) <= 0.0 + 1e-9);
    }

    void aPanHoldsTooUntilReset()
    {
        CentroidPlot plot;
        plot.resize(640, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        addPoints(plot, 0, 100);
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 100, 2000);
        const double upper_before = xUpper(plot);
        auto *panner = plot.canvas()->findChild<QwtPlotPanner *>(QStringLiteral("plotPanner"));
        QVERIFY(panner);
        emit panner->panned(plot.canvas()->width() / 4, 0);  // as a middle-button drag ends
        QVERIFY(plot.view().isHeld());
        const double panned_upper = xUpper(plot);
        QVERIFY2(panned_upper < upper_before,
                 qPrintable(QStringLiteral("%1 %2").arg(panned_upper).arg(upper_before)));
        addPoints(plot, 100, 200);
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 200, 2000);
        QTest::qWait(120);
        QCOMPARE(xUpper(plot), panned_upper);
        plot.view().reset();
        QVERIFY(!plot.view().isHeld());
        QVERIFY(xUpper(plot) >= 19.9);
    }

    void aMoveOfTheStarRestartsTheTrace()
    {
        CentroidPlot plot;
        plot.addCentroid(0.0, 100.0, 100.0);
        plot.addCentroid(0.1, 100.2, 100.1);
        QCOMPARE(plot.sampleCount(), 2);
        plot.addCentroid(0.2, 103.0, 100.0);  // three pixels away: a new reference
        QCOMPARE(plot.sampleCount(), 1);
    }

    // Samples that stop for 15 s (the window's live view resting while a wizard runs)
    // and resume: the curves break there; on the screen the gap's middle has no curve.
    void theTraceBreaksWhereTheSamplesStopped()
    {
        CentroidPlot plot;
        plot.resize(800, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        addPoints(plot, 0, 50);     // 0 .. 4.9 s
        addPoints(plot, 200, 250);  // 20 .. 24.9 s
        QTRY_COMPARE_WITH_TIMEOUT(plot.shownCount(), 100, 2000);
        QCOMPARE(plot.shownSegmentCount(), 2);
        plot.replot();
        const QImage image = plot.canvas()->grab().toImage();
        QVERIFY(curvePixelsInColumn(image, plot.transform(QwtAxis::XBottom, 2.45)) > 0);
        QCOMPARE(curvePixelsInColumn(image, plot.transform(QwtAxis::XBottom, 12.5)), 0);
        QVERIFY(curvePixelsInColumn(image, plot.transform(QwtAxis::XBottom, 22.45)) > 0);
    }

    void aGapIsLongAgainstTheUsualIntervalAndAtLeastASecond()
    {
        QCOMPARE(traceSegmentStarts({}), std::vector<int>{});
        QCOMPARE(traceSegmentStarts({3.0}), std::vector<int>{0});
        QVector<double> steady, paused, slow;
        for (int i = 0; i < 40; ++i) {
            steady.push_back(0.1 * i);
            paused.push_back(0.1 * i + (i >= 25 ? 15.0 : 0.0) + (i >= 32 ? 0.8 : 0.0));
            slow.push_back(2.0 * i + (i % 3 == 0 ? 0.3 : 0.0));
        }
        QCOMPARE(traceSegmentStarts(steady), std::vector<int>{0});
        QCOMPARE(traceSegmentStarts(paused), (std::vector<int>{0, 25}));  // 0.9 s is no gap (under 1 s)
        QCOMPARE(traceSegmentStarts(slow), std::vector<int>{0});  // a slow sensor's 2 s is its rhythm
        QCOMPARE(traceSegmentStarts({0.0, 0.1, 0.2, 0.3, 5.0, 5.1, 5.2}, {2.0, 5.0}), (std::vector<int>{0, 4}));
    }

private:
    // Points 0.1 s apart, a few hundredths of a pixel about the reference.
    static void addPoints(CentroidPlot &plot, int from, int to)
    {
        for (int i = from; i < to; ++i)
            plot.addCentroid(0.1 * i, 100.0 + 0.01 * std::sin(i), 200.0 + 0.01 * std::cos(i));
    }
    // Pixels of either curve's colour in one column of the canvas.
    static int curvePixelsInColumn(const QImage &image, double x)
    {
        const int column = static_cast<int>(x + 0.5);
        int count = 0;
        for (int y = 0; y < image.height(); ++y) {
            const QRgb c = image.pixel(column, y);
            count += (c == qRgb(200, 60, 40) || c == qRgb(40, 90, 200)) ? 1 : 0;
        }
        return count;
    }
    static double xLower(const CentroidPlot &plot)
    {
        return plot.axisScaleDiv(QwtAxis::XBottom).lowerBound();
    }
    static double xUpper(const CentroidPlot &plot)
    {
        return plot.axisScaleDiv(QwtAxis::XBottom).upperBound();
    }
};

QTEST_MAIN(CentroidPlotTest)
#include "centroid_plot_test.moc"
