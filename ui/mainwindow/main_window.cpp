#include "ui/mainwindow/main_window.h"

#include "core/geometry/camera_model.h"
#include "core/units/pixel_scale.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/log/event_log.h"
#include "ui/log/log_panel.h"
#include "ui/mainwindow/device_panel.h"
#include "ui/planner/detector_map_widget.h"
#include "ui/plots/centroid_plot.h"

#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>

namespace starbench::ui {

MainWindow::MainWindow(hal::Bench &bench, QWidget *parent) : QMainWindow(parent), bench_(bench)
{
    setWindowTitle(tr("StarBench — %1").arg(QString::fromStdString(bench.description)));
    setObjectName(QStringLiteral("mainWindow"));
    resize(1400, 900);

    const hal::SensorInfo info = bench.star_sensor->info();
    const Angle fov = Angle::degrees(info.field_of_view_deg);
    const PixelScale scale = PixelScale::fromFieldOfView(fov, info.width_px);

    log_ = new EventLog(this);
    acquisition_ = new LiveAcquisition(*bench.star_sensor, this);
    jog_ = new JogController(*bench.turntable, scale.pixelAngle().inArcseconds(), *log_, this);

    live_view_ = new LiveViewWidget(this);
    live_view_->setObjectName(QStringLiteral("liveView"));
    setCentralWidget(live_view_);

    detector_map_ = new DetectorMapWidget(CameraModel::fromFieldOfView(fov, info.width_px, info.height_px), this);
    centroid_plot_ = new CentroidPlot(this);
    addDock(tr("Turntable"), QStringLiteral("dockTurntable"), new JogPanel(*jog_, this), Qt::RightDockWidgetArea);
    addDock(tr("Planner"), QStringLiteral("dockPlanner"), detector_map_, Qt::RightDockWidgetArea);
    addDock(tr("Plots"), QStringLiteral("dockPlots"), centroid_plot_, Qt::BottomDockWidgetArea);
    addDock(tr("Devices"), QStringLiteral("dockDevices"), new DevicePanel(bench, this), Qt::BottomDockWidgetArea);
    addDock(tr("Log"), QStringLiteral("dockLog"), new LogPanel(*log_, this), Qt::BottomDockWidgetArea);

    connect(acquisition_, &LiveAcquisition::frameReady, this, [this](const LiveFrame &frame) {
        live_view_->showFrame(frame);
        if (frame.spot)
            centroid_plot_->addCentroid(frame.timestamp_s, frame.spot->x_px, frame.spot->y_px);
    });
    connect(acquisition_, &LiveAcquisition::captureFailed, log_, &EventLog::error);
    connect(jog_, &JogController::statusChanged, detector_map_,
            [this](const hal::TurntableStatus &s) { detector_map_->showTablePosition(s.position); });

    auto *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    auto *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        view->addAction(dock->toggleViewAction());

    statusBar()->showMessage(tr("IFOV %1\" (%2° / %3 px)")
                                 .arg(scale.pixelAngle().inArcseconds(), 0, 'f', 3)
                                 .arg(info.field_of_view_deg)
                                 .arg(info.width_px));
    log_->info(tr("bench ready: %1").arg(QString::fromStdString(bench.description)));
    acquisition_->start();
}

MainWindow::~MainWindow()
{
    acquisition_->stop();
}

QDockWidget *MainWindow::addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(content);
    addDockWidget(area, dock);
    return dock;
}

} // namespace starbench::ui
