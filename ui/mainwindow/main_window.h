#pragma once

#include <QMainWindow>

namespace starbench::hal {
struct Bench;
}

namespace starbench::ui {

class CentroidPlot;
class DetectorMapWidget;
class EventLog;
class JogController;
class LiveAcquisition;
class LiveViewWidget;

// The workstation's main window: the live star-spot view in the centre, and docks for
// the turntable jog, the planner's detector map, the plots, the devices and the log.
// It wires the workflow classes to their widgets and holds no logic of its own.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(hal::Bench &bench, QWidget *parent = nullptr);
    ~MainWindow() override;

    LiveAcquisition &liveAcquisition() { return *acquisition_; }
    JogController &jogController() { return *jog_; }
    LiveViewWidget &liveView() { return *live_view_; }
    EventLog &eventLog() { return *log_; }

private:
    QDockWidget *addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area);

    hal::Bench &bench_;
    EventLog *log_;
    LiveAcquisition *acquisition_;
    JogController *jog_;
    LiveViewWidget *live_view_;
    DetectorMapWidget *detector_map_;
    CentroidPlot *centroid_plot_;
};

} // namespace starbench::ui
