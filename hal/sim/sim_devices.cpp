#include "hal/sim/sim_devices.h"

#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace starbench::hal::sim {

bool SimTurntable::waitUntilStopped(std::chrono::milliseconds timeout)
{
    return world_->waitTableStopped(std::chrono::duration<double>(timeout).count());
}

SensorInfo SimStarSensor::info() const
{
    const SimConfig &c = world_->config();
    const double adc_top = std::exp2(c.detector.adc_bits) - 1.0;
    const double full_well_adu = c.detector.bias_adu + c.detector.full_well_e / world_->gainEPerAdu();
    return {c.optics.width_px, c.optics.height_px, c.optics.field_of_view_deg, c.detector.adc_bits,
            static_cast<std::uint16_t>(std::min(adc_top, std::floor(full_well_adu)))};
}

Frame SimStarSensor::captureFull()
{
    const SimConfig &c = world_->config();
    return world_->expose({0, 0, c.optics.width_px, c.optics.height_px}, &last_truth_);
}

Frame SimStarSensor::captureWindow(const PixelWindow &window)
{
    const SimConfig &c = world_->config();
    const int x0 = std::max(window.x, 0);
    const int y0 = std::max(window.y, 0);
    // 64-bit ends: a window from the network may be as wide as an int allows.
    const long long x1 = std::min<long long>(static_cast<long long>(window.x) + window.width, c.optics.width_px);
    const long long y1 = std::min<long long>(static_cast<long long>(window.y) + window.height, c.optics.height_px);
    if (x1 <= x0 || y1 <= y0)
        throw DeviceFault("star sensor window (" + std::to_string(window.x) + ", " + std::to_string(window.y)
                          + ", " + std::to_string(window.width) + " x " + std::to_string(window.height)
                          + ") does not overlap the detector");
    return world_->expose({x0, y0, static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)}, &last_truth_);
}

} // namespace starbench::hal::sim
