#include "core/measure/static_te_run.h"

#include "core/geometry/attitude.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

StaticTeRunResult runStaticTemporalError(hal::StarSensor &sensor, hal::StarSimulator &simulator,
                                         const StaticTeRunConfig &config)
{
    if (!(config.duration_s > 0.0) || !std::isfinite(config.duration_s))
        throw std::invalid_argument("static TE duration must be positive, got " + std::to_string(config.duration_s) + " s");
    if (!(config.max_invalid_fraction >= 0.0 && config.max_invalid_fraction < 1.0))
        throw std::invalid_argument("the allowed share of invalid outputs must be in [0, 1)");
    simulator.setMode(hal::StarSimulatorMode::StaticPattern);
    sensor.setAttitudeRate(config.attitude_rate_hz);
    const auto count = static_cast<std::size_t>(std::llround(config.duration_s * config.attitude_rate_hz));
    if (count < 4)
        throw std::invalid_argument("static TE needs at least 4 attitude outputs; " + std::to_string(config.duration_s)
                                    + " s at " + std::to_string(config.attitude_rate_hz) + " Hz gives "
                                    + std::to_string(count));

    StaticTeRunResult result;
    std::vector<double> time_s;
    std::vector<Eigen::Quaterniond> attitudes;
    for (std::size_t i = 0; i < count; ++i) {
        const hal::AttitudeSample s = sensor.nextAttitude();
        result.samples.push_back(s);
        if (!s.valid) {
            ++result.invalid_samples;
            continue;
        }
        time_s.push_back(s.timestamp_s);
        attitudes.push_back(fromScalarFirst({s.q_w, s.q_x, s.q_y, s.q_z}));
    }
    if (result.invalid_samples > config.max_invalid_fraction * static_cast<double>(count))
        throw std::invalid_argument(std::to_string(result.invalid_samples) + " of " + std::to_string(count)
                                    + " attitude outputs were invalid (fewer than two stars): is the static "
                                      "pattern in view?");
    // Invalid outputs leave gaps; the analysis refuses them unless its
    // max_interval_deviation allows, because the spectrum assumes even sampling.
    result.temporal_error = staticTemporalErrorFromAttitudes(time_s, attitudes, config.analysis);
    return result;
}

} // namespace starbench
