#include "ui/plots/centroid_plot.h"
#include "ui/plots/plot_interaction.h"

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

private:
    // Points 0.1 s apart, a few hundredths of a pixel about the reference.
    static void addPoints(CentroidPlot &plot, int from, int to)
    {
        for (int i = from; i < to; ++i)
            plot.addCentroid(0.1 * i, 100.0 + 0.01 * std::sin(i), 200.0 + 0.01 * std::cos(i));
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
