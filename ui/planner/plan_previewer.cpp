#include "ui/planner/plan_previewer.h"

#include <QtConcurrent>

namespace starbench::ui {

PlanPreviewer::PlanPreviewer(QObject *parent) : QObject(parent)
{
    debounce_.setSingleShot(true);
    debounce_.setInterval(kDebounceMs);
    connect(&debounce_, &QTimer::timeout, this, &PlanPreviewer::startPending);
    connect(&watcher_, &QFutureWatcher<PlanPreview>::finished, this, &PlanPreviewer::finished);
}

PlanPreviewer::~PlanPreviewer()
{
    // The build holds copies of its inputs only; waiting keeps it from outliving the pool's user.
    watcher_.waitForFinished();
}

void PlanPreviewer::request(const PlanParameters &parameters, const PlanInstrument &instrument)
{
    ++generation_;
    if (plannedPositions(parameters) <= kSyncPositions) {
        pending_.reset();
        debounce_.stop();
        preview_ = computePlanPreview(parameters, instrument);
        emit pendingChanged(isPending());
        emit previewChanged();
        return;
    }
    pending_ = Request{parameters, instrument};
    debounce_.start();
    emit pendingChanged(true);
}

void PlanPreviewer::clear()
{
    ++generation_;
    pending_.reset();
    debounce_.stop();
    preview_.reset();
    emit pendingChanged(isPending());
    emit previewChanged();
}

void PlanPreviewer::startPending()
{
    if (!pending_ || building_)
        return;  // a running build calls back here when it ends
    const Request request = *pending_;
    pending_.reset();
    running_generation_ = generation_;
    building_ = true;
    watcher_.setFuture(QtConcurrent::run(
        [request] { return computePlanPreview(request.parameters, request.instrument); }));
    emit buildStarted();
}

void PlanPreviewer::finished()
{
    building_ = false;
    if (running_generation_ == generation_) {
        preview_ = watcher_.result();
        emit previewChanged();
    } else {
        ++dropped_;
    }
    if (pending_ && !debounce_.isActive())
        startPending();
    emit pendingChanged(isPending());
}

} // namespace starbench::ui
