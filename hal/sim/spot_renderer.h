#pragma once

#include "hal/api/star_sensor.h"
#include "hal/sim/alias_table.h"
#include "hal/sim/background_model.h"
#include "hal/sim/fast_random.h"
#include "hal/sim/sim_config.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <vector>

namespace starbench::hal::sim {

// What falls on the detector during one exposure.
struct ExposureScene {
    double exposure_s = 0.1;
    double sensor_temperature_c = 20.0;
    double gain_e_per_adu = 1.0;  // as set on the sensor now
    // Each star in view: its noise-free spot centre in detector pixels at mid-exposure and
    // the photons it brings in this exposure. A star that moves during the exposure (the
    // table turning) runs at constant speed from centre - smear / 2 to centre + smear / 2,
    // its photons spread evenly over that path.
    struct Star {
        double x_px = 0.0;
        double y_px = 0.0;
        double photons = 0.0;
        double smear_x_px = 0.0;
        double smear_y_px = 0.0;
    };
    std::vector<Star> stars;
};

// Renders one exposure of a region of the detector.
//
// Every pixel starts from a draw of the exact distribution of a pixel with no star on
// it (makeBackgroundTable: background light and dark signal with Poisson shot noise,
// Gaussian read noise, bias, rounding). Its fixed pattern (PRNU on the background light,
// DSNU on the dark signal) is added as an offset rounded up or down at random in
// proportion, so the pixel's mean is exact. Then the pixel's share of the star (the
// Gaussian PSF integrated over the pixel's sensitive square, the fill factor, times the
// quantum efficiency and the pixel's response) and, for a hot pixel, its extra dark
// signal arrive as Poisson electrons (a rounded Gaussian beyond 30 e-), which by the
// additivity of Poisson counts is the same as drawing the total at once. Full-well and
// ADC clipping come last. With shot noise off, every pixel is computed directly.
//
// A smeared star (the spot moving during the exposure) is the PSF integrated along its
// path: the midpoint rule over time, with points at most kSmearPointSpacingPsf PSF widths
// apart, each carrying an equal share of the photons, so the flux is conserved exactly
// and the profile is the path integral to well under 1 %.
//
// The fixed patterns (PRNU, DSNU, hot pixels) are functions of `fixed_pattern_seed` and
// the pixel, the same in every frame. Thread-safe: render() only reads.
class SpotRenderer {
public:
    static constexpr double kSmearPointSpacingPsf = 0.2;
    // The points (x, y, photons) a star is integrated over: itself when it does not move.
    static std::vector<ExposureScene::Star> pathPoints(const ExposureScene::Star &star, double psf_sigma_px);

    SpotRenderer(const DetectorConfig &detector, const SpotConfig &spot, int width_px, int height_px,
                 std::uint64_t fixed_pattern_seed);

    void render(const ExposureScene &scene, const PixelWindow &region, const AliasTable &background,
                std::vector<std::uint16_t> &pixels, Xoshiro256pp &rng) const;

    // The background pixel of this scene, for makeBackgroundTable.
    BackgroundLevel backgroundLevel(const ExposureScene &scene) const;
    // Dark current per pixel per second at a temperature (doubling law).
    double darkRateEPerS(double temperature_c) const;
    double prnu(int col, int row) const;  // relative response - 1
    double dsnu(int col, int row) const;  // relative dark signal - 1
    ~SpotRenderer();
    const std::vector<std::size_t> &hotPixels() const { return hot_pixels_; }  // sorted row-major indices

private:
    // What every exact pixel of one exposure shares, worked out once per frame.
    struct FrameConstants {
        double background_e;   // background light per pixel
        double dark_e;         // dark signal of a normal pixel
        double hot_dark_e;     // dark signal of a hot pixel
        double read_var_e2;
        double gain_e_per_adu;
        double adu_max;
        double saturation_adu;  // full well, in ADU, or the ADC's top
        bool fixed_pattern;     // PRNU/DSNU offsets big enough to show (>= 0.01 ADU RMS)
    };
    FrameConstants frameConstants(const ExposureScene &scene) const;
    // Adds a star share and a hot pixel's extra dark signal to a background draw.
    double addSignalAdu(double background_adu, std::size_t index, double star_e, double prnu, const FrameConstants &k,
                        Xoshiro256pp &rng, std::normal_distribution<double> &unit_normal) const;
    // The whole pixel without shot noise (detector.shot_noise off).
    double noiselessPixelAdu(std::size_t index, double star_e, double prnu, double dsnu, const FrameConstants &k,
                             Xoshiro256pp &rng, std::normal_distribution<double> &unit_normal) const;

    DetectorConfig detector_;
    SpotConfig spot_;
    int width_px_;
    int height_px_;
    std::uint64_t pattern_seed_;
    std::vector<std::size_t> hot_pixels_;
    // PRNU and DSNU of every pixel, built on the first frame that needs them (a hash a
    // pixel is too slow for whole frames).
    struct PatternMaps {
        std::vector<float> prnu;
        std::vector<float> dsnu;
    };
    const PatternMaps &patternMaps() const;

    // Random 16-bit uniforms that round a fixed-pattern offset up with the probability of
    // its fraction, so that the pixel's mean stays exact: four from each draw of the
    // frame's generator, carried from row to row.
    struct RoundingBits {
        std::uint64_t bits = 0;
        int left = 0;
    };
    // A row's background draws plus the fixed-pattern offset.
    void renderBackgroundRow(std::uint16_t *out, int width, std::size_t first_index, int row, int first_col,
                             const FrameConstants &k, const PatternMaps *maps, const AliasTable &background,
                             Xoshiro256pp &rng, RoundingBits &round_up) const;
    mutable std::once_flag maps_once_;
    mutable std::unique_ptr<PatternMaps> maps_;
    mutable std::atomic<std::uint64_t> pixels_drawn_{0};
};

} // namespace starbench::hal::sim
