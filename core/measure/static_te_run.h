#pragma once

#include "core/analysis/static_temporal_error.h"
#include "hal/api/star_sensor.h"
#include "hal/api/star_simulator.h"

#include <vector>

namespace starbench {

struct StaticTeRunConfig {
    double duration_s = 1800.0;          // the method: at least 30 minutes
    double attitude_rate_hz = 5.0;       // the sensor's output rate (the paper: 5 Hz)
    double max_invalid_fraction = 0.01;  // more invalid outputs than this fail the run
    StaticTemporalErrorOptions analysis;
};

struct StaticTeRunResult {
    std::vector<hal::AttitudeSample> samples;  // every output, valid or not
    int invalid_samples = 0;
    StaticTemporalError temporal_error;
};

// The static-simulator temporal-error test (method 1.1): switch the star simulator to
// its static pattern, record the sensor's attitude stream for the duration, and analyse
// the valid outputs. Throws hal::DeviceFault from the devices, std::invalid_argument for
// a bad configuration or when too many outputs are invalid.
StaticTeRunResult runStaticTemporalError(hal::StarSensor &sensor, hal::StarSimulator &simulator,
                                         const StaticTeRunConfig &config);

} // namespace starbench
