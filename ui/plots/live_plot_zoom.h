#pragma once

#include <QObject>

class QwtPlot;
class QwtPlotZoomer;

namespace starbench::ui {

// addPlotInteraction for a plot that a ui/plots builder draws again and again as data
// comes in (a builder resets the axes; LivePlotView is for a plot whose owner only sets
// new samples). Until the operator zooms or pans, the axes follow the data: rebuilt()
// takes the new axes as the zoom base. A zoom or pan is put back after every rebuild;
// stepping back to the base follows the data again (autoscale).
class LivePlotZoom : public QObject {
    Q_OBJECT
public:
    explicit LivePlotZoom(QwtPlot &plot);  // owned by the plot
    // Call after the plot's items or axes were rebuilt.
    void rebuilt();
    QwtPlotZoomer *zoomer() const { return zoomer_; }
    bool isZoomed() const;

private:
    void zoomedTo();
    void holdPannedView();

    QwtPlot &plot_;
    QwtPlotZoomer *zoomer_;
};

} // namespace starbench::ui
