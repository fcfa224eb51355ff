#include "core/session/session_records.h"

#include <stdexcept>

namespace starbench {

std::string stepStatusName(StepStatus status)
{
    switch (status) {
    case StepStatus::Done:
        return "done";
    case StepStatus::Skipped:
        return "skipped";
    case StepStatus::Failed:
        return "failed";
    }
    throw std::invalid_argument("step status " + std::to_string(static_cast<int>(status)) +
                                " is not a StepStatus");
}

std::optional<StepStatus> stepStatusFromName(std::string_view name)
{
    for (StepStatus status : {StepStatus::Done, StepStatus::Skipped, StepStatus::Failed}) {
        if (name == stepStatusName(status))
            return status;
    }
    return std::nullopt;
}

std::string eventLevelName(EventLevel level)
{
    switch (level) {
    case EventLevel::Info:
        return "info";
    case EventLevel::Warning:
        return "warning";
    case EventLevel::Error:
        return "error";
    }
    throw std::invalid_argument("event level " + std::to_string(static_cast<int>(level)) +
                                " is not an EventLevel");
}

std::optional<EventLevel> eventLevelFromName(std::string_view name)
{
    for (EventLevel level : {EventLevel::Info, EventLevel::Warning, EventLevel::Error}) {
        if (name == eventLevelName(level))
            return level;
    }
    return std::nullopt;
}

} // namespace starbench
