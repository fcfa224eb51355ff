#include "ui/reviewer/session_timeline.h"

#include "core/plan/plan.h"
#include "ui/report/report_format.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace starbench::ui {
namespace {

bool startsWith(const std::string &text, std::string_view prefix)
{
    return text.compare(0, prefix.size(), prefix) == 0;
}

// The runner's event texts that begin and end a pause (core/run/run_execution.cpp).
bool beginsPause(const EventRecord &e)
{
    return startsWith(e.text, "run paused") || startsWith(e.text, "run held");
}

bool endsPause(const EventRecord &e)
{
    return startsWith(e.text, "run resumed") || startsWith(e.text, "resumed by a person") ||
           startsWith(e.text, "run aborted") || startsWith(e.text, "run stopped") ||
           startsWith(e.text, "run finished");
}

QString stepStatusText(StepStatus status)
{
    switch (status) {
    case StepStatus::Done:
        return SessionTimeline::tr("done");
    case StepStatus::Skipped:
        return SessionTimeline::tr("skipped");
    case StepStatus::Failed:
        return SessionTimeline::tr("failed");
    }
    return {};
}

TimelineTone toneOf(StepStatus status)
{
    return status == StepStatus::Done
               ? TimelineTone::Normal
               : (status == StepStatus::Skipped ? TimelineTone::Warning : TimelineTone::Error);
}

TimelineTone toneOf(EventLevel level)
{
    return level == EventLevel::Info
               ? TimelineTone::Normal
               : (level == EventLevel::Warning ? TimelineTone::Warning : TimelineTone::Error);
}

std::map<int, Procedure> stepParts(const std::string &plan_json)
{
    std::map<int, Procedure> parts;
    if (plan_json.empty())
        return parts;
    try {
        for (const PlanStep &step : planFromJson(plan_json).steps)
            parts[step.index] = step.part;
    } catch (const std::exception &) {
        parts.clear(); // a plan this version cannot read: no parts lane
    }
    return parts;
}

void addSteps(const std::vector<StepOutcome> &steps, const std::map<int, Procedure> &parts,
              std::vector<TimelineItem> &items)
{
    std::vector<StepOutcome> by_time = steps;
    std::stable_sort(by_time.begin(), by_time.end(),
                     [](const StepOutcome &a, const StepOutcome &b) { return a.started_s < b.started_s; });
    std::optional<TimelineItem> part;
    std::optional<Procedure> part_of;
    for (const StepOutcome &s : by_time) {
        const auto found = parts.find(s.step_index);
        const QString part_name =
            found == parts.end() ? QString() : QString::fromStdString(procedureName(found->second));
        QString detail =
            SessionTimeline::tr("Step %1%2: %3, %n attempt(s), bench time %4 s to %5 s", nullptr, s.attempts)
                .arg(s.step_index)
                .arg(part_name.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(part_name))
                .arg(stepStatusText(s.status), formatNumber(s.started_s, 3), formatNumber(s.finished_s, 3));
        if (!s.reason.empty())
            detail +=
                QLatin1Char('\n') + SessionTimeline::tr("Reason: %1").arg(QString::fromStdString(s.reason));
        detail += QLatin1Char('\n') +
                  SessionTimeline::tr("Table at rotation %1°, tilt %2°")
                      .arg(formatNumber(s.readback_rotation_deg, 4), formatNumber(s.readback_tilt_deg, 4));
        items.push_back({TimelineLane::Steps, s.started_s, std::max(s.started_s, s.finished_s),
                         toneOf(s.status), QString::number(s.step_index), detail});
        if (found == parts.end())
            continue;
        if (part && part_of == found->second) {
            part->end_s = std::max(part->end_s, s.finished_s);
            part->tone = std::max(part->tone, toneOf(s.status));
            continue;
        }
        if (part)
            items.push_back(*part);
        part_of = found->second;
        part = TimelineItem{TimelineLane::Parts, s.started_s, std::max(s.started_s, s.finished_s),
                            toneOf(s.status),    part_name,   {}};
    }
    if (part)
        items.push_back(*part);
    for (TimelineItem &item : items)
        if (item.lane == TimelineLane::Parts)
            item.detail = SessionTimeline::tr("Part %1: bench time %2 s to %3 s")
                              .arg(item.label, formatNumber(item.start_s, 3), formatNumber(item.end_s, 3));
}

void addEvents(const std::vector<EventRecord> &events, double end_of_recording_s,
               std::vector<TimelineItem> &items)
{
    std::optional<TimelineItem> pause;
    for (const EventRecord &e : events) {
        const QString text = QString::fromStdString(e.text);
        const QString detail = SessionTimeline::tr("%1 s (%2 UTC), %3: %4")
                                   .arg(formatNumber(e.timestamp_s, 3), QString::fromStdString(e.utc),
                                        QString::fromStdString(eventLevelName(e.level)), text);
        if (pause && endsPause(e)) {
            pause->end_s = std::max(pause->start_s, e.timestamp_s);
            pause->detail +=
                QLatin1Char('\n') +
                SessionTimeline::tr("Ended at %1 s: %2").arg(formatNumber(e.timestamp_s, 3), text);
            items.push_back(*pause);
            pause.reset();
        } else if (!pause && beginsPause(e)) {
            pause = TimelineItem{TimelineLane::Pauses,          e.timestamp_s, e.timestamp_s, toneOf(e.level),
                                 SessionTimeline::tr("paused"), detail};
        }
        const TimelineLane lane = e.level == EventLevel::Info ? TimelineLane::Events : TimelineLane::Faults;
        items.push_back({lane, e.timestamp_s, e.timestamp_s, toneOf(e.level), text, detail});
    }
    if (pause) {
        pause->end_s = std::max(pause->start_s, end_of_recording_s);
        pause->detail += QLatin1Char('\n') + SessionTimeline::tr("Not resumed before the recording ends.");
        items.push_back(*pause);
    }
}

void addLab(const std::vector<EnvironmentRecord> &environment, std::vector<TimelineItem> &items)
{
    for (const EnvironmentRecord &r : environment)
        items.push_back({TimelineLane::Lab, r.timestamp_s, r.timestamp_s,
                         r.in_range ? TimelineTone::Normal : TimelineTone::Warning,
                         QStringLiteral("%1 °C").arg(formatNumber(r.temperature_c, 2)),
                         SessionTimeline::tr("%1 s: lab %2 °C, %3 %RH, %4 hPa; sensor %5 °C; %6")
                             .arg(formatNumber(r.timestamp_s, 3), formatNumber(r.temperature_c, 2),
                                  formatNumber(r.relative_humidity_pct, 1), formatNumber(r.pressure_hpa, 1),
                                  formatNumber(r.sensor_temperature_c, 2),
                                  r.in_range ? SessionTimeline::tr("within the lab limits")
                                             : SessionTimeline::tr("OUT of the lab limits"))});
}

} // namespace

SessionTimeline::SessionTimeline(std::vector<TimelineItem> items) : items_(std::move(items))
{
    std::stable_sort(items_.begin(), items_.end(), [](const TimelineItem &a, const TimelineItem &b) {
        return a.lane != b.lane ? a.lane < b.lane : a.start_s < b.start_s;
    });
    for (std::size_t i = 0; i < items_.size(); ++i) {
        start_s_ = i == 0 ? items_[i].start_s : std::min(start_s_, items_[i].start_s);
        end_s_ = i == 0 ? items_[i].end_s : std::max(end_s_, items_[i].end_s);
    }
}

std::vector<TimelineItem> SessionTimeline::itemsIn(TimelineLane lane) const
{
    std::vector<TimelineItem> of_lane;
    for (const TimelineItem &item : items_)
        if (item.lane == lane)
            of_lane.push_back(item);
    return of_lane;
}

int SessionTimeline::itemAt(TimelineLane lane, double time_s, double tolerance_s) const
{
    int nearest = -1;
    double nearest_distance = tolerance_s;
    for (std::size_t i = 0; i < items_.size(); ++i) {
        const TimelineItem &item = items_[i];
        if (item.lane != lane)
            continue;
        if (!item.isInstant() && time_s >= item.start_s && time_s <= item.end_s)
            return static_cast<int>(i);
        const double distance =
            time_s < item.start_s ? item.start_s - time_s : std::max(0.0, time_s - item.end_s);
        if (distance <= nearest_distance) {
            nearest_distance = distance;
            nearest = static_cast<int>(i);
        }
    }
    return nearest;
}

QString timelineLaneName(TimelineLane lane)
{
    switch (lane) {
    case TimelineLane::Parts:
        return SessionTimeline::tr("Parts");
    case TimelineLane::Steps:
        return SessionTimeline::tr("Steps");
    case TimelineLane::Pauses:
        return SessionTimeline::tr("Pauses");
    case TimelineLane::Faults:
        return SessionTimeline::tr("Faults");
    case TimelineLane::Events:
        return SessionTimeline::tr("Events");
    case TimelineLane::Lab:
        return SessionTimeline::tr("Lab");
    }
    return {};
}

SessionTimeline buildSessionTimeline(const std::vector<StepOutcome> &steps,
                                     const std::vector<EventRecord> &events,
                                     const std::vector<EnvironmentRecord> &environment,
                                     const std::string &plan_json)
{
    std::vector<TimelineItem> items;
    addSteps(steps, stepParts(plan_json), items);
    addLab(environment, items);
    double end_s = 0.0;
    for (const TimelineItem &item : items)
        end_s = std::max(end_s, item.end_s);
    for (const EventRecord &e : events)
        end_s = std::max(end_s, e.timestamp_s);
    addEvents(events, end_s, items);
    return SessionTimeline(std::move(items));
}

} // namespace starbench::ui
