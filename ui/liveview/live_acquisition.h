#pragma once

#include "ui/liveview/frame_preview.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>

namespace starbench::hal {
class StarSensor;
}

namespace starbench::ui {

// Keeps the live view fed: on each tick, if no capture is under way, captures a full
// frame on a worker thread and turns it into a LiveFrame there, then hands it to the UI
// thread through frameReady. At most one capture is in flight, so a slow sensor lowers
// the frame rate instead of queueing work. Lives on the UI thread.
class LiveAcquisition : public QObject {
    Q_OBJECT
public:
    LiveAcquisition(hal::StarSensor &sensor, QObject *parent = nullptr);
    ~LiveAcquisition() override;

    void start(int interval_ms = 0);
    void stop();
    bool isRunning() const { return timer_.isActive(); }
    void setStretch(Stretch stretch) { stretch_ = stretch; }
    std::uint64_t framesDelivered() const { return frames_delivered_; }
    const LiveFrame &lastFrame() const { return last_frame_; }

signals:
    void frameReady(const starbench::ui::LiveFrame &frame);
    void captureFailed(const QString &message);

private:
    void tick();
    void collect();

    hal::StarSensor &sensor_;
    QTimer timer_;
    QFutureWatcher<LiveFrame> watcher_;
    Stretch stretch_ = Stretch::Log;
    std::uint64_t frames_delivered_ = 0;
    LiveFrame last_frame_;
    QString last_error_;
};

} // namespace starbench::ui
