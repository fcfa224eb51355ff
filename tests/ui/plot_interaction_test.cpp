#include "ui/plots/plot_interaction.h"

#include <QTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>

using namespace starbench::ui;

// Every result plot zooms, pans and reads out coordinates.
class PlotInteractionTest : public QObject {
    Q_OBJECT
private slots:
    void zoomsIntoARectangleAndBackToTheWholePlot()
    {
        QwtPlot plot;
        auto *curve = new QwtPlotCurve;
        curve->setSamples(QVector<double>{0, 10}, QVector<double>{0, 100});
        curve->attach(&plot);
        plot.setAxisScale(QwtAxis::XBottom, 0, 10);
        plot.setAxisScale(QwtAxis::YLeft, 0, 100);
        plot.show();
        plot.replot();
        QwtPlotZoomer *zoomer = addPlotInteraction(plot);
        QVERIFY(zoomer);
        QCOMPARE(zoomer->trackerMode(), QwtPicker::AlwaysOn);
        QVERIFY(plot.canvas()->findChild<QwtPlotPanner *>(QStringLiteral("plotPanner")));

        zoomer->zoom(QRectF(2.0, 20.0, 3.0, 30.0));
        plot.replot();
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).lowerBound(), 2.0);
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).upperBound(), 5.0);
        QCOMPARE(zoomer->zoomRectIndex(), 1u);
        zoomer->zoom(0);  // what Ctrl + right button does
        plot.replot();
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).lowerBound(), 0.0);
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).upperBound(), 10.0);
    }

    void aLiveViewHoldsItsZoomOverNewDataUntilReset()
    {
        QwtPlot plot;
        auto *curve = new QwtPlotCurve;
        curve->attach(&plot);
        plot.show();
        LivePlotView view(plot);
        QVector<double> x{0, 10}, y{0, 100};
        curve->setSamples(x, y);
        view.update();
        QCOMPARE(view.zoomer().zoomBase().right(), 10.0);  // the base follows the autoscaled axes
        view.zoomer().zoom(QRectF(2.0, 20.0, 3.0, 30.0));
        x.push_back(50);
        y.push_back(500);
        curve->setSamples(x, y);
        view.update();
        QVERIFY(view.isHeld());
        QCOMPARE(plot.axisScaleDiv(QwtAxis::XBottom).upperBound(), 5.0);
        view.zoomer().zoom(0);
        QVERIFY(!view.isHeld());
        QVERIFY(plot.axisAutoScale(QwtAxis::XBottom));
        QVERIFY(plot.axisScaleDiv(QwtAxis::XBottom).upperBound() >= 50.0);
        QVERIFY(view.zoomer().zoomBase().right() >= 50.0);
    }
};

QTEST_MAIN(PlotInteractionTest)
#include "plot_interaction_test.moc"
