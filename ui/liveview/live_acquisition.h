#pragma once

#include "ui/liveview/frame_preview.h"

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>
#include <QTimer>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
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
// framesDropped). With the default interval of 0 the captures run back to back in one
// loop on a worker thread, each started the moment the previous one is in, without a
// round trip through the UI thread's event loop (so a busy UI thread does not lower the
// frame rate); a capture the UI thread has not yet taken is replaced by the next one
// (counted in framesDropped). A positive interval paces the captures from a timer
// instead. Lives on the UI thread; the loop, on a thread of its own, touches only the
// sensor and the mailbox.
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
    static Capture captureFrom(hal::StarSensor &sensor);  // a frame or the sensor's error
    void tick();
    void captureLoop();
    void takeMailbox();
    void captured();
    void handleCapture(Capture capture);
    void process(Capture capture);
    void processed();

    hal::StarSensor &sensor_;
    QTimer timer_;
    bool running_ = false;
    bool chained_ = false;  // interval 0: the capture loop runs
    QFutureWatcher<Capture> capture_watcher_;
    // The capture loop (interval 0) and what it hands the UI thread; guarded by loop_mutex_.
    std::mutex loop_mutex_;
    std::condition_variable loop_wake_;
    bool loop_wanted_ = false;   // the loop continues while set
    bool loop_active_ = false;   // a loop is running (it clears this itself as it ends)
    std::optional<Capture> mailbox_;
    bool mailbox_posted_ = false;  // a takeMailbox call is queued
    std::atomic<std::uint64_t> mailbox_dropped_{0};
    QFuture<void> loop_future_;
    QThreadPool loop_pool_;  // the loop's own thread: it never blocks the global pool's workers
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
