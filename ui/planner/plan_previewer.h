#pragma once

#include "ui/planner/plan_preview.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <optional>

namespace starbench::ui {

// Keeps a PlanPreview of the latest parameters. A small plan is built at once on the UI
// thread; a large one (more than kSyncPositions table positions: a 5000-point LSFE plan
// takes tens of ms) after a debounce, on the thread pool, one build at a time. A result
// for parameters that have since changed is dropped: only the latest request is shown.
// Lives on the UI thread; previewChanged is emitted there.
class PlanPreviewer : public QObject {
    Q_OBJECT
public:
    static constexpr long long kSyncPositions = 1000;
    static constexpr int kDebounceMs = 150;

    explicit PlanPreviewer(QObject *parent = nullptr);
    ~PlanPreviewer() override;

    // Asks for the preview of these parameters.
    void request(const PlanParameters &parameters, const PlanInstrument &instrument);
    // No valid parameters: forgets the preview and any pending request.
    void clear();

    // The preview of the latest request, once it is ready.
    const std::optional<PlanPreview> &preview() const { return preview_; }
    bool isPending() const { return pending_.has_value() || building_; }
    // A build is out on the thread pool (until its result has been taken or dropped).
    bool isBuilding() const { return building_; }
    // Results computed off the UI thread and dropped because they were stale.
    int droppedResults() const { return dropped_; }

signals:
    void previewChanged();
    void pendingChanged(bool pending);
    // A build has gone out to the thread pool; its result is handled on this thread later.
    void buildStarted();

private:
    struct Request {
        PlanParameters parameters;
        PlanInstrument instrument;
    };
    void startPending();
    void finished();

    QTimer debounce_;
    QFutureWatcher<PlanPreview> watcher_;
    std::optional<Request> pending_;   // waiting for the debounce or for the running build
    quint64 generation_ = 0;           // counts requests and clears
    quint64 running_generation_ = 0;
    bool building_ = false;            // set with the future, cleared when its result is handled
    std::optional<PlanPreview> preview_;
    int dropped_ = 0;
};

} // namespace starbench::ui
