#include "ui/liveview/live_acquisition.h"

#include "hal/api/star_sensor.h"

#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace starbench::ui {
namespace {
constexpr int kPreviewMaxPx = 512;
constexpr int kZoomWindowPx = 21;
} // namespace

LiveAcquisition::LiveAcquisition(hal::StarSensor &sensor, QObject *parent) : QObject(parent), sensor_(sensor)
{
    connect(&timer_, &QTimer::timeout, this, &LiveAcquisition::tick);
    connect(&watcher_, &QFutureWatcher<LiveFrame>::finished, this, &LiveAcquisition::collect);
}

LiveAcquisition::~LiveAcquisition()
{
    timer_.stop();
    watcher_.waitForFinished();
}

void LiveAcquisition::start(int interval_ms)
{
    timer_.start(interval_ms);
}

void LiveAcquisition::stop()
{
    timer_.stop();
}

void LiveAcquisition::tick()
{
    if (watcher_.isRunning())
        return;
    const Stretch stretch = stretch_;
    hal::StarSensor *sensor = &sensor_;
    watcher_.setFuture(QtConcurrent::run([sensor, stretch] {
        try {
            return processFrame(sensor->captureFull(), kPreviewMaxPx, kZoomWindowPx, stretch);
        } catch (const std::exception &e) {
            LiveFrame failed;
            failed.error = QString::fromUtf8(e.what());
            return failed;
        }
    }));
}

void LiveAcquisition::collect()
{
    LiveFrame frame = watcher_.result();
    if (!frame.error.isEmpty()) {
        // A failing sensor says so once per new message, not at every tick.
        const QString message = QStringLiteral("live capture failed: %1").arg(frame.error);
        if (message != last_error_)
            emit captureFailed(message);
        last_error_ = message;
        return;
    }
    last_frame_ = std::move(frame);
    last_error_.clear();
    ++frames_delivered_;
    emit frameReady(last_frame_);
}

} // namespace starbench::ui
