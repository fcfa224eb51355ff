#pragma once

#include "ui/liveview/frame_preview.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>

namespace starbench::hal {
class StarSensor;
}

namespace starbench::ui {

// Keeps the live view fed, in two stages on worker threads: a capture (captureFull) and
// its processing into a LiveFrame (preview, stretch, spot detection, zoom), handed to the
// UI thread through frameReady. At most one capture is in flight, so a slow sensor lowers
// the frame rate instead of queueing work; while a frame is processed the next capture
// already runs, so the rate is the slower stage's, not their sum. A frame captured while
// the previous one is still being processed waits; a newer one replaces it (counted in
// framesDropped). With the default interval of 0 each capture starts the next (no timer
// spinning on the UI thread); a positive interval paces the captures. Lives on the UI thread.
class LiveAcquisition : public QObject {
    Q_OBJECT
public:
    LiveAcquisition(hal::StarSensor &sensor, QObject *parent = nullptr);
    ~LiveAcquisition() override;

    void start(int interval_ms = 0);
    void stop();
    bool isRunning() const { return running_; }
    // Applies from the next capture on.
    void setStretch(Stretch stretch) { options_.stretch = stretch; }
    Stretch stretch() const { return options_.stretch; }
    // Both apply from the next frame processed.
    void setLevels(const LevelsChoice &levels) { options_.levels = levels; }
    void setGainEPerAdu(double gain_e_per_adu) { options_.gain_e_per_adu = gain_e_per_adu; }
    const LiveOptions &options() const { return options_; }
    std::uint64_t framesDelivered() const { return frames_delivered_; }
    std::uint64_t framesDropped() const { return frames_dropped_; }
    const LiveFrame &lastFrame() const { return last_frame_; }

signals:
    void frameReady(const starbench::ui::LiveFrame &frame);
    void captureFailed(const QString &message);

private:
    struct Capture {
        std::shared_ptr<const hal::Frame> frame;  // shared: the future's result is copied out
        double capture_ms = 0.0;
        QString error;
    };
    void tick();
    void captured();
    void process(Capture capture);
    void processed();
    void scheduleNext(bool after_failure);

    hal::StarSensor &sensor_;
    QTimer timer_;
    bool running_ = false;
    bool chained_ = false;  // interval 0: each capture, once in, starts the next
    QFutureWatcher<Capture> capture_watcher_;
    QFutureWatcher<LiveFrame> process_watcher_;
    std::optional<Capture> waiting_;  // captured while the processing stage was busy
    LiveOptions options_;
    std::shared_ptr<LiveBuffers> buffers_;  // used by the one processing in flight
    std::uint64_t frames_delivered_ = 0;
    std::uint64_t frames_dropped_ = 0;
    LiveFrame last_frame_;
    QString last_error_;
};

} // namespace starbench::ui
