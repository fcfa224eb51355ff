#include "ui/plots/centroid_plot.h"

#include <QTest>

using namespace starbench::ui;

// The live centroid trace keeps its last 600 points about their reference, restarts when
// the star moves, and redraws later instead of at every point.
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

    void aMoveOfTheStarRestartsTheTrace()
    {
        CentroidPlot plot;
        plot.addCentroid(0.0, 100.0, 100.0);
        plot.addCentroid(0.1, 100.2, 100.1);
        QCOMPARE(plot.sampleCount(), 2);
        plot.addCentroid(0.2, 103.0, 100.0);  // three pixels away: a new reference
        QCOMPARE(plot.sampleCount(), 1);
    }
};

QTEST_MAIN(CentroidPlotTest)
#include "centroid_plot_test.moc"
