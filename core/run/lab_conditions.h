#pragma once

#include "core/run/runner.h"

#include <string>

namespace starbench {

// One environment reading with the sensor's temperature, judged against the limits
// (lab temperature and humidity; the sensor's own temperature is recorded, not judged).
EnvironmentRecord environmentRecordOf(const hal::EnvironmentReading &reading, double sensor_temperature_c,
                                      const LabLimits &limits);

// What is out of range in a reading, naming each quantity, its value and the limit it
// crosses ("lab temperature 30.0 degC above the maximum 23.0 degC"); empty when in range.
std::string outOfRangeText(const EnvironmentRecord &record, const LabLimits &limits);

// `value` with `decimals` digits after the point, for messages.
std::string fixedText(double value, int decimals);

} // namespace starbench
