#include "ui/liveview/live_acquisition.h"

#include "hal/api/device_fault.h"
#include "hal/api/star_sensor.h"

#include <QtConcurrent/QtConcurrentRun>
#include <chrono>
#include <exception>

namespace starbench::ui {
namespace {

constexpr int kRetryAfterFailureMs = 200;

double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

LiveAcquisition::LiveAcquisition(hal::StarSensor &sensor, QObject *parent)
    : QObject(parent), sensor_(sensor), buffers_(std::make_shared<LiveBuffers>())
{
    loop_pool_.setMaxThreadCount(1);
    try {
        options_.saturation_adu = sensor.info().saturation_adu;
        options_.gain_e_per_adu = sensor.gainEPerAdu();
    } catch (const hal::DeviceFault &) {
        // A sensor that does not answer yet: the defaults stand, the captures will say why.
    }
    connect(&timer_, &QTimer::timeout, this, &LiveAcquisition::tick);
    connect(&capture_watcher_, &QFutureWatcher<Capture>::finished, this, &LiveAcquisition::captured);
    connect(&process_watcher_, &QFutureWatcher<LiveFrame>::finished, this, &LiveAcquisition::processed);
}

LiveAcquisition::~LiveAcquisition()
{
    stop();
    loop_future_.waitForFinished();
    capture_watcher_.waitForFinished();
    process_watcher_.waitForFinished();
}

void LiveAcquisition::start(int interval_ms)
{
    running_ = true;
    chained_ = interval_ms <= 0;
    if (chained_) {
        timer_.stop();
        std::lock_guard lock(loop_mutex_);
        loop_wanted_ = true;
        if (!loop_active_) {
            loop_active_ = true;
            loop_future_ = QtConcurrent::run(&loop_pool_, [this] { captureLoop(); });
        }
    } else {
        {
            std::lock_guard lock(loop_mutex_);
            loop_wanted_ = false;
        }
        loop_wake_.notify_all();
        timer_.start(interval_ms);
    }
}

void LiveAcquisition::stop()
{
    running_ = false;
    timer_.stop();
    {
        std::lock_guard lock(loop_mutex_);
        loop_wanted_ = false;
    }
    loop_wake_.notify_all();
}

void LiveAcquisition::captureLoop()
{
    hal::StarSensor *sensor = &sensor_;
    for (;;) {
        {
            std::lock_guard lock(loop_mutex_);
            if (!loop_wanted_) {
                loop_active_ = false;
                return;
            }
        }
        Capture capture = captureFrom(*sensor);
        const bool failed = !capture.error.isEmpty();
        std::unique_lock lock(loop_mutex_);
        if (mailbox_ && mailbox_->error.isEmpty())
            ++mailbox_dropped_;  // the UI thread has not taken the previous frame yet
        mailbox_ = std::move(capture);
        if (!mailbox_posted_) {
            mailbox_posted_ = true;
            QMetaObject::invokeMethod(this, &LiveAcquisition::takeMailbox, Qt::QueuedConnection);
        }
        // A failing sensor is asked again a little later, not in a tight loop.
        if (failed)
            loop_wake_.wait_for(lock, std::chrono::milliseconds(kRetryAfterFailureMs), [this] { return !loop_wanted_; });
    }
}

void LiveAcquisition::takeMailbox()
{
    std::optional<Capture> capture;
    {
        std::lock_guard lock(loop_mutex_);
        capture.swap(mailbox_);
        mailbox_posted_ = false;
    }
    frames_dropped_ += mailbox_dropped_.exchange(0);
    if (capture)
        handleCapture(std::move(*capture));
}

LiveAcquisition::Capture LiveAcquisition::captureFrom(hal::StarSensor &sensor)
{
    Capture capture;
    try {
        const auto start = std::chrono::steady_clock::now();
        capture.frame = std::make_shared<const hal::Frame>(sensor.captureFull());
        capture.capture_ms = msSince(start);
    } catch (const std::exception &e) {
        capture.error = QString::fromUtf8(e.what());
    }
    return capture;
}

void LiveAcquisition::tick()
{
    if (capture_watcher_.isRunning())
        return;
    hal::StarSensor *sensor = &sensor_;
    capture_watcher_.setFuture(QtConcurrent::run([sensor] { return captureFrom(*sensor); }));
}

void LiveAcquisition::captured()
{
    handleCapture(capture_watcher_.result());
}

void LiveAcquisition::handleCapture(Capture capture)
{
    const bool failed = !capture.error.isEmpty();
    if (failed) {
        // A failing sensor says so once per new message, not at every attempt.
        const QString message = tr("live capture failed: %1").arg(capture.error);
        if (message != last_error_)
            emit captureFailed(message);
        last_error_ = message;
        return;
    }
    last_error_.clear();
    if (process_watcher_.isRunning()) {
        if (waiting_)
            ++frames_dropped_;
        waiting_ = std::move(capture);
        return;
    }
    process(std::move(capture));
}

void LiveAcquisition::process(Capture capture)
{
    const LiveOptions options = options_;
    std::shared_ptr<LiveBuffers> buffers = buffers_;
    std::shared_ptr<const hal::Frame> frame = std::move(capture.frame);
    const double capture_ms = capture.capture_ms;
    process_watcher_.setFuture(QtConcurrent::run([frame, capture_ms, options, buffers] {
        try {
            const auto start = std::chrono::steady_clock::now();
            LiveFrame live = processFrame(*frame, options, *buffers);
            live.capture_ms = capture_ms;
            live.raw = frame;
            live.process_ms = msSince(start);
            return live;
        } catch (const std::exception &e) {
            LiveFrame failed;
            failed.error = QString::fromUtf8(e.what());
            return failed;
        }
    }));
}

void LiveAcquisition::processed()
{
    LiveFrame frame = process_watcher_.result();
    if (waiting_) {
        Capture next = std::move(*waiting_);
        waiting_.reset();
        process(std::move(next));
    }
    if (!frame.error.isEmpty()) {
        const QString message = tr("live view: %1").arg(frame.error);
        if (message != last_error_)
            emit captureFailed(message);
        last_error_ = message;
        return;
    }
    last_frame_ = std::move(frame);
    ++frames_delivered_;
    emit frameReady(last_frame_);
}

} // namespace starbench::ui
