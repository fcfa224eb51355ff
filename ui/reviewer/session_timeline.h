#pragma once

#include "core/session/session_records.h"

#include <QCoreApplication>
#include <QString>
#include <string>
#include <vector>

namespace starbench::ui {

// The lanes of a session's timeline, top to bottom, on one bench-time axis.
enum class TimelineLane { Parts, Steps, Pauses, Faults, Events, Lab };
inline constexpr int kTimelineLaneCount = 6;

// How an item is drawn: in the run's colour, as a warning or as an error.
enum class TimelineTone { Normal, Warning, Error };

// One thing that happened: a span (a step, a part, a pause) or an instant (an event, a
// lab reading; start_s == end_s), in bench seconds.
struct TimelineItem {
    TimelineLane lane = TimelineLane::Events;
    double start_s = 0.0;
    double end_s = 0.0;
    TimelineTone tone = TimelineTone::Normal;
    QString label;   // short, drawn on the item when it is wide enough
    QString detail;  // everything known of it, shown when it is clicked
    bool isInstant() const { return end_s <= start_s; }
};

// A session as a timeline, in the manner of an observatory's "analyze" view: the parts of
// the procedure, each step (done, skipped or failed), the pauses and holds, the faults
// (warnings and errors of the event log), the other events and each lab reading.
class SessionTimeline {
    Q_DECLARE_TR_FUNCTIONS(SessionTimeline)
public:
    SessionTimeline() = default;
    explicit SessionTimeline(std::vector<TimelineItem> items);

    const std::vector<TimelineItem> &items() const { return items_; }
    std::vector<TimelineItem> itemsIn(TimelineLane lane) const;
    // The bench time the first item starts and the last ends (0, 0 when empty).
    double startS() const { return start_s_; }
    double endS() const { return end_s_; }
    bool empty() const { return items_.empty(); }

    // The index of the item of `lane` under `time_s`: a span that holds it, else the nearest
    // instant within `tolerance_s`; -1 when there is none.
    int itemAt(TimelineLane lane, double time_s, double tolerance_s) const;

private:
    std::vector<TimelineItem> items_;
    double start_s_ = 0.0;
    double end_s_ = 0.0;
};

// The lane's name for the axis ("Parts", "Steps", ...), translated.
QString timelineLaneName(TimelineLane lane);

// Builds the timeline of a read session. `plan_json` (the header's) names each step's part;
// a plan that cannot be read leaves the Parts lane empty. A pause is the span from "run
// paused" (or "run held") to the next "run resumed" / "resumed by a person", or to the end
// of the recording when the session stopped while paused.
SessionTimeline buildSessionTimeline(const std::vector<StepOutcome> &steps, const std::vector<EventRecord> &events,
                                     const std::vector<EnvironmentRecord> &environment, const std::string &plan_json);

} // namespace starbench::ui
