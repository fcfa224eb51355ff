#pragma once

#include <QObject>

class QwtPlot;
class QwtPlotZoomer;

namespace starbench::ui {

// What every result plot offers: drag a rectangle with the left button to zoom (Shift +
// right button steps back, Ctrl + right button returns to the whole plot), drag with the
// middle button to pan, the coordinates under the mouse as a readout, and a right-click
// menu to reset the zoom and to export the plot as PNG, SVG or CSV (ui/plots/plot_export). Call it once the
// plot holds its data: the zoom starts from the current axes. Returns the zoomer.
QwtPlotZoomer *addPlotInteraction(QwtPlot &plot);

// The same for a live plot whose data keep coming: a zoom or a pan holds its view while
// new points arrive, until the user resets it (Ctrl + right button, or "Reset zoom"),
// which returns to autoscale. A pan counts as a zoom step, so Shift + right button steps
// back over it. The owner sets new samples, or has a ui/plots builder draw the plot
// again, and then calls update() instead of replot(); redraw throttling stays the owner's.
class LivePlotView : public QObject {
    Q_OBJECT
public:
    explicit LivePlotView(QwtPlot &plot);

    bool isHeld() const;
    // Replots; while the view is not held, the zoom's base follows the autoscaled axes.
    void update();
    // Back to autoscale, as Ctrl + right button does.
    void reset();
    QwtPlotZoomer &zoomer() const { return *zoomer_; }

private:
    void holdPannedView();

    QwtPlot &plot_;
    QwtPlotZoomer *zoomer_;
};

} // namespace starbench::ui
