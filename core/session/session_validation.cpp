#include "core/session/session_validation.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

bool isLeapYear(int year)
{
    return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

// YYYY-MM-DD, a day that exists.
bool isIsoDate(const std::string &text)
{
    if (text.size() != 10 || text[4] != '-' || text[7] != '-')
        return false;
    for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u}) {
        if (std::isdigit(static_cast<unsigned char>(text[i])) == 0)
            return false;
    }
    const int year = std::stoi(text.substr(0, 4));
    const int month = std::stoi(text.substr(5, 2));
    const int day = std::stoi(text.substr(8, 2));
    if (month < 1 || month > 12 || day < 1)
        return false;
    constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const int days_in_month = kDays[month - 1] + (month == 2 && isLeapYear(year) ? 1 : 0);
    return day <= days_in_month;
}

std::string captureName(const CaptureRecord &capture)
{
    return "capture " + std::to_string(capture.capture_index) + " of step " +
           std::to_string(capture.step_index);
}

// Indices must be unique within a step: they are the rows' keys.
void requireUnique(std::vector<int> indices, const std::string &what, int step_index)
{
    std::sort(indices.begin(), indices.end());
    const auto repeated = std::adjacent_find(indices.begin(), indices.end());
    if (repeated != indices.end())
        throw std::invalid_argument("step " + std::to_string(step_index) + ": " + what + " " +
                                    std::to_string(*repeated) + " appears more than once");
}

} // namespace

void validateSessionHeader(const SessionHeader &header)
{
    for (const CalibratedEquipment &item : header.identity.equipment) {
        if (item.name.empty())
            throw std::invalid_argument("session header: an equipment item has no name");
        if (!item.calibration_due.empty() && !isIsoDate(item.calibration_due))
            throw std::invalid_argument("session header: equipment '" + item.name + "': calibration_due '" +
                                        item.calibration_due + "' is not a date (YYYY-MM-DD)");
    }
}

void validateCapture(const CaptureRecord &capture)
{
    if (capture.capture_index < 0)
        throw std::invalid_argument(captureName(capture) + ": capture_index is negative");
    if (capture.window_width < 0 || capture.window_height < 0)
        throw std::invalid_argument(captureName(capture) + ": the window size " +
                                    std::to_string(capture.window_width) + " x " +
                                    std::to_string(capture.window_height) + " is negative");
    const auto area =
        static_cast<std::size_t>(capture.window_width) * static_cast<std::size_t>(capture.window_height);
    if (!capture.window_pixels.empty() && capture.window_pixels.size() != area)
        throw std::invalid_argument(
            captureName(capture) + ": window_pixels holds " + std::to_string(capture.window_pixels.size()) +
            " pixels, the " + std::to_string(capture.window_width) + " x " +
            std::to_string(capture.window_height) + " window " + std::to_string(area));
}

void validateEvent(const EventRecord &event)
{
    eventLevelName(event.level); // throws for a value outside the enum
}

void validateStepRecords(const StepRecords &step)
{
    const int index = step.outcome.step_index;
    const std::string name = "step " + std::to_string(index);
    if (index < 0)
        throw std::invalid_argument(name + ": step_index is negative");
    stepStatusName(step.outcome.status);
    if (step.outcome.attempts < 0)
        throw std::invalid_argument(name + ": attempts is negative");

    std::vector<int> capture_indices;
    capture_indices.reserve(step.captures.size());
    for (const CaptureRecord &capture : step.captures) {
        if (capture.step_index != index)
            throw std::invalid_argument(name + ": " + captureName(capture) + " belongs to another step");
        validateCapture(capture);
        capture_indices.push_back(capture.capture_index);
    }
    requireUnique(std::move(capture_indices), "capture_index", index);

    std::vector<int> sample_indices;
    sample_indices.reserve(step.attitudes.size());
    for (const AttitudeRecord &sample : step.attitudes) {
        const std::string sample_name = "attitude sample " + std::to_string(sample.sample_index);
        if (sample.step_index != index)
            throw std::invalid_argument(name + ": " + sample_name + " has step_index " +
                                        std::to_string(sample.step_index));
        if (sample.sample_index < 0)
            throw std::invalid_argument(name + ": " + sample_name + ": sample_index is negative");
        sample_indices.push_back(sample.sample_index);
    }
    requireUnique(std::move(sample_indices), "attitude sample_index", index);

    for (const EventRecord &event : step.events)
        validateEvent(event);
}

} // namespace starbench
