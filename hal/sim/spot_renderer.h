#pragma once

#include "hal/api/star_sensor.h"
#include "hal/sim/sim_config.h"

#include <optional>
#include <random>

namespace starbench::hal::sim {

// What falls on the detector during one exposure.
struct ExposureScene {
    double exposure_s = 0.1;
    double sensor_temperature_c = 20.0;
    // Noise-free spot centre in detector pixels and its total photo-electrons;
    // nothing when the star is off or off the detector.
    std::optional<double> star_x_px;
    std::optional<double> star_y_px;
    double star_electrons = 0.0;
};

// Renders a pixel-integrated Gaussian spot over background and dark signal, with shot
// noise, read noise, gain, bias, full-well clipping and ADC quantisation, into the
// pixels of `region`. Shot and read noise are drawn as one Gaussian where the expected
// signal is at least 10 e- (var = signal + read^2), as Poisson plus Gaussian below.
class SpotRenderer {
public:
    explicit SpotRenderer(const DetectorConfig &detector, const SpotConfig &spot)
        : detector_(detector), spot_(spot) {}

    void render(const ExposureScene &scene, const PixelWindow &region,
                std::vector<std::uint16_t> &pixels, std::mt19937_64 &rng) const;

    // Dark current per pixel per second at a temperature (doubling law).
    double darkRateEPerS(double temperature_c) const;

private:
    DetectorConfig detector_;
    SpotConfig spot_;
};

} // namespace starbench::hal::sim
