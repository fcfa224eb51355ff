#include "hal/sim/spot_renderer.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace starbench::hal::sim {
namespace {

// Fraction of a 1-D Gaussian (width sigma, centred at `centre`) that falls on the
// sensitive part of pixel `pixel`: a centred segment of width `sensitive` (<= 1 px).
double pixelFraction(int pixel, double centre, double sigma, double sensitive)
{
    const double k = 1.0 / (std::sqrt(2.0) * sigma);
    const double half = 0.5 * sensitive;
    return 0.5 * (std::erf((pixel + half - centre) * k) - std::erf((pixel - half - centre) * k));
}

// An exact Poisson draw for a small mean (below 30 e-), by multiplying uniforms until
// they fall below exp(-mean) (Knuth): mean + 1 uniforms on average, no set-up, which suits
// the faint pixels at the edge of a star's box, each with its own mean.
double smallPoisson(double mean, Xoshiro256pp &rng)
{
    const double limit = std::exp(-mean);
    int count = 0;
    double product = rng.uniform();
    while (product > limit) {
        ++count;
        product *= rng.uniform();
    }
    return count;
}

constexpr std::uint64_t kPrnuStream = 0x5052'4E55ull;  // "PRNU"
constexpr std::uint64_t kDsnuStream = 0x4453'4E55ull;  // "DSNU"
constexpr std::uint64_t kHotStream = 0x484F'5421ull;   // "HOT!"

} // namespace

SpotRenderer::SpotRenderer(const DetectorConfig &detector, const SpotConfig &spot, int width_px, int height_px,
                           std::uint64_t fixed_pattern_seed)
    : detector_(detector), spot_(spot), width_px_(width_px), height_px_(height_px), pattern_seed_(fixed_pattern_seed)
{
    // Hot pixels: a fixed, seeded set.
    const auto total = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
    const auto count = static_cast<std::size_t>(std::llround(detector.hot_pixel_fraction * static_cast<double>(total)));
    Xoshiro256pp rng(splitMix64(fixed_pattern_seed ^ kHotStream));
    while (hot_pixels_.size() < std::min(count, total)) {
        const auto index = static_cast<std::size_t>(rng() % total);
        if (std::find(hot_pixels_.begin(), hot_pixels_.end(), index) == hot_pixels_.end())
            hot_pixels_.push_back(index);
    }
    std::sort(hot_pixels_.begin(), hot_pixels_.end());
}

SpotRenderer::~SpotRenderer() = default;

std::vector<ExposureScene::Star> SpotRenderer::pathPoints(const ExposureScene::Star &star, double psf_sigma_px)
{
    const double length_px = std::hypot(star.smear_x_px, star.smear_y_px);
    // A cap far beyond any rate a table holds in view (tens of thousands of pixels).
    constexpr double kMaxPoints = 100000.0;
    const double wanted = std::ceil(length_px / (kSmearPointSpacingPsf * std::max(psf_sigma_px, 0.05)));
    const int count = static_cast<int>(std::clamp(wanted, 1.0, kMaxPoints));
    if (count == 1)
        return {star};
    std::vector<ExposureScene::Star> points;
    points.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        const double along = (k + 0.5) / count - 0.5;  // fraction of the path from its middle
        points.push_back({star.x_px + along * star.smear_x_px, star.y_px + along * star.smear_y_px,
                          star.photons / count, 0.0, 0.0});
    }
    return points;
}

const SpotRenderer::PatternMaps &SpotRenderer::patternMaps() const
{
    std::call_once(maps_once_, [this] {
        auto maps = std::make_unique<PatternMaps>();
        const auto total = static_cast<std::size_t>(width_px_) * static_cast<std::size_t>(height_px_);
        maps->prnu.resize(total);
        maps->dsnu.resize(total);
        for (int r = 0; r < height_px_; ++r)
            for (int c = 0; c < width_px_; ++c) {
                const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(width_px_) + c;
                maps->prnu[i] = static_cast<float>(prnu(c, r));
                maps->dsnu[i] = static_cast<float>(dsnu(c, r));
            }
        maps_ = std::move(maps);
    });
    return *maps_;
}

double SpotRenderer::darkRateEPerS(double temperature_c) const
{
    return detector_.dark_current_e_per_s
           * std::exp2((temperature_c - detector_.dark_reference_c) / detector_.dark_doubling_c);
}

double SpotRenderer::prnu(int col, int row) const
{
    return 0.01 * detector_.prnu_pct
           * hashedDeviate(pattern_seed_ ^ kPrnuStream, static_cast<std::uint64_t>(row) * width_px_ + col);
}

double SpotRenderer::dsnu(int col, int row) const
{
    return 0.01 * detector_.dsnu_pct
           * hashedDeviate(pattern_seed_ ^ kDsnuStream, static_cast<std::uint64_t>(row) * width_px_ + col);
}

BackgroundLevel SpotRenderer::backgroundLevel(const ExposureScene &scene) const
{
    return {(detector_.background_e_per_s + darkRateEPerS(scene.sensor_temperature_c)) * scene.exposure_s,
            detector_.read_noise_e,
            scene.gain_e_per_adu,
            detector_.bias_adu,
            std::exp2(detector_.adc_bits) - 1.0,
            detector_.shot_noise};
}

SpotRenderer::FrameConstants SpotRenderer::frameConstants(const ExposureScene &scene) const
{
    FrameConstants k{};
    k.background_e = detector_.background_e_per_s * scene.exposure_s;
    k.dark_e = darkRateEPerS(scene.sensor_temperature_c) * scene.exposure_s;
    k.hot_dark_e = detector_.hot_pixel_dark_e_per_s * scene.exposure_s;
    k.read_var_e2 = detector_.read_noise_e * detector_.read_noise_e;
    k.gain_e_per_adu = scene.gain_e_per_adu;
    k.adu_max = std::exp2(detector_.adc_bits) - 1.0;
    k.saturation_adu = std::min(k.adu_max, detector_.bias_adu + detector_.full_well_e / scene.gain_e_per_adu);
    const double pattern_rms_e = std::hypot(0.01 * detector_.prnu_pct * k.background_e, 0.01 * detector_.dsnu_pct * k.dark_e);
    k.fixed_pattern = pattern_rms_e / scene.gain_e_per_adu >= 0.01;
    return k;
}

double SpotRenderer::addSignalAdu(double background_adu, std::size_t index, double star_e, double prnu,
                                  const FrameConstants &k, Xoshiro256pp &rng,
                                  std::normal_distribution<double> &unit_normal) const
{
    double extra_e = star_e * (1.0 + prnu);
    if (std::binary_search(hot_pixels_.begin(), hot_pixels_.end(), index))
        extra_e += k.hot_dark_e - k.dark_e;
    double electrons = 0.0;
    if (extra_e >= 30.0) {
        electrons = std::max(0.0, std::round(extra_e + std::sqrt(extra_e) * unit_normal(rng)));
    } else if (extra_e > 0.0) {
        electrons = smallPoisson(extra_e, rng);
    }
    return std::min(background_adu + electrons / k.gain_e_per_adu, k.saturation_adu);
}

double SpotRenderer::noiselessPixelAdu(std::size_t index, double star_e, double prnu, double dsnu,
                                       const FrameConstants &k, Xoshiro256pp &rng,
                                       std::normal_distribution<double> &unit_normal) const
{
    const bool hot = std::binary_search(hot_pixels_.begin(), hot_pixels_.end(), index);
    double electrons = (k.background_e + star_e) * (1.0 + prnu) + (hot ? k.hot_dark_e : k.dark_e) * (1.0 + dsnu);
    if (k.read_var_e2 > 0.0)
        electrons += detector_.read_noise_e * unit_normal(rng);
    return std::min(detector_.bias_adu + std::min(electrons, detector_.full_well_e) / k.gain_e_per_adu, k.saturation_adu);
}

void SpotRenderer::renderBackgroundRow(std::uint16_t *out, int width, std::size_t first_index, int row, int first_col,
                                       const FrameConstants &k, const PatternMaps *maps, const AliasTable &background,
                                       Xoshiro256pp &rng, RoundingBits &round_up) const
{
    const int adu_max = static_cast<int>(k.adu_max);
    if (!k.fixed_pattern) {
        for (int c = 0; c < width; ++c)
            out[c] = background.sample(rng);
        return;
    }
    const double background_adu = k.background_e / k.gain_e_per_adu;
    const double dark_adu = k.dark_e / k.gain_e_per_adu;
    // The offset in 1 / 65536 ADU, lifted by 2^40 units so that truncation floors it:
    // integer parts and fractions without a floating-point floor per pixel.
    constexpr double kUnitsPerAdu = 65536.0;
    constexpr std::int64_t kLift = std::int64_t{1} << 40;
    // The offsets of the row first, then the draws: a tight loop with the generator and
    // the rounding bits in local copies, in registers.
    thread_local std::vector<std::int64_t> row_units;
    row_units.resize(static_cast<std::size_t>(width));
    const double lift = static_cast<double>(kLift);
    if (maps) {
        const float *prnu_row = maps->prnu.data() + first_index;
        const float *dsnu_row = maps->dsnu.data() + first_index;
        for (int c = 0; c < width; ++c) {
            const double offset = background_adu * prnu_row[c] + dark_adu * dsnu_row[c];
            row_units[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(offset * kUnitsPerAdu + lift) - kLift;
        }
    } else {
        for (int c = 0; c < width; ++c) {
            const double offset = background_adu * prnu(first_col + c, row) + dark_adu * dsnu(first_col + c, row);
            row_units[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(offset * kUnitsPerAdu + lift) - kLift;
        }
    }
    Xoshiro256pp local = rng;
    std::uint64_t bits = round_up.bits;
    int left = round_up.left;
    for (int c = 0; c < width; ++c) {
        const std::uint16_t drawn = background.sampleFrom(local());
        if (left == 0) {
            bits = local();
            left = 4;
        }
        const std::int64_t units = row_units[static_cast<std::size_t>(c)];
        const int up = static_cast<std::uint32_t>(bits & 0xFFFF) < static_cast<std::uint32_t>(units & 0xFFFF) ? 1 : 0;
        bits >>= 16;
        --left;
        const int value = drawn + static_cast<int>(units >> 16) + up;
        out[c] = static_cast<std::uint16_t>(std::clamp(value, 0, adu_max));
    }
    rng = local;
    round_up.bits = bits;
    round_up.left = left;
}

void SpotRenderer::render(const ExposureScene &scene, const PixelWindow &region, const AliasTable &background,
                          std::vector<std::uint16_t> &pixels, Xoshiro256pp &rng) const
{
    const auto count = static_cast<std::size_t>(region.width) * static_cast<std::size_t>(region.height);
    pixels.resize(count);
    const FrameConstants k = frameConstants(scene);
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    // The fixed pattern comes from the maps once a bench has drawn enough pixels to repay
    // building them (a full frame at once, or some hundred windows); until then, and on a
    // bench that takes only a few windows, each pixel is hashed.
    constexpr std::uint64_t kMapsAfterPixels = 256 * 256;
    const std::uint64_t drawn = pixels_drawn_.fetch_add(count, std::memory_order_relaxed) + count;
    const PatternMaps *maps = k.fixed_pattern && drawn >= kMapsAfterPixels ? &patternMaps() : nullptr;
    RoundingBits round_up;

    // Each star's box (5 sigma and a pixel), in region coordinates, with its separable PSF.
    struct StarBox {
        int c0, c1, r0, r1;
        std::vector<double> fx, fy;
        double electrons;
    };
    std::vector<StarBox> boxes;
    const double defocus2 = spot_.defocus_sigma_px * spot_.defocus_sigma_px;
    const double sx = std::sqrt(spot_.psf_sigma_x_px * spot_.psf_sigma_x_px + defocus2);
    const double sy = std::sqrt(spot_.psf_sigma_y_px * spot_.psf_sigma_y_px + defocus2);
    const double sensitive = std::sqrt(std::clamp(detector_.fill_factor, 0.01, 1.0));
    std::vector<ExposureScene::Star> points;
    for (const ExposureScene::Star &star : scene.stars) {
        const std::vector<ExposureScene::Star> path = pathPoints(star, std::min(sx, sy));
        points.insert(points.end(), path.begin(), path.end());
    }
    for (const ExposureScene::Star &star : points) {
        StarBox b;
        b.electrons = star.photons * detector_.quantum_efficiency;
        b.c0 = std::max(0, static_cast<int>(std::floor(star.x_px - 5.0 * sx - 1.0)) - region.x);
        b.c1 = std::min(region.width - 1, static_cast<int>(std::ceil(star.x_px + 5.0 * sx + 1.0)) - region.x);
        b.r0 = std::max(0, static_cast<int>(std::floor(star.y_px - 5.0 * sy - 1.0)) - region.y);
        b.r1 = std::min(region.height - 1, static_cast<int>(std::ceil(star.y_px + 5.0 * sy + 1.0)) - region.y);
        if (b.electrons <= 0.0 || b.c0 > b.c1 || b.r0 > b.r1)
            continue;
        for (int c = b.c0; c <= b.c1; ++c)
            b.fx.push_back(pixelFraction(region.x + c, star.x_px, sx, sensitive));
        for (int r = b.r0; r <= b.r1; ++r)
            b.fy.push_back(pixelFraction(region.y + r, star.y_px, sy, sensitive));
        boxes.push_back(std::move(b));
    }
    auto in_any_box = [&boxes](int r, int c) {
        return std::any_of(boxes.begin(), boxes.end(),
                           [&](const StarBox &b) { return r >= b.r0 && r <= b.r1 && c >= b.c0 && c <= b.c1; });
    };
    // Star electrons of the current row, and which of its pixels lie in some box.
    std::vector<double> row_star_e(static_cast<std::size_t>(region.width), 0.0);
    std::vector<char> row_in_box(static_cast<std::size_t>(region.width), 0);

    for (int r = 0; r < region.height; ++r) {
        const int row = region.y + r;
        std::uint16_t *out = pixels.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(region.width);
        const std::size_t row_index = static_cast<std::size_t>(row) * static_cast<std::size_t>(width_px_);
        bool star_row = false;
        for (const StarBox &b : boxes) {
            if (r < b.r0 || r > b.r1)
                continue;
            if (!star_row) {
                std::fill(row_star_e.begin(), row_star_e.end(), 0.0);
                std::fill(row_in_box.begin(), row_in_box.end(), 0);
                star_row = true;
            }
            const double row_e = b.electrons * b.fy[static_cast<std::size_t>(r - b.r0)];
            for (int c = b.c0; c <= b.c1; ++c) {
                row_star_e[static_cast<std::size_t>(c)] += row_e * b.fx[static_cast<std::size_t>(c - b.c0)];
                row_in_box[static_cast<std::size_t>(c)] = 1;
            }
        }
        if (!detector_.shot_noise) {
            for (int c = 0; c < region.width; ++c) {
                const int col = region.x + c;
                const bool in_box = star_row && row_in_box[static_cast<std::size_t>(c)];
                const double pixel_star_e = in_box ? row_star_e[static_cast<std::size_t>(c)] : 0.0;
                const double adu = noiselessPixelAdu(row_index + col, pixel_star_e, prnu(col, row), dsnu(col, row), k,
                                                     rng, unit_normal);
                out[c] = static_cast<std::uint16_t>(std::clamp(std::round(adu), 0.0, k.adu_max));
            }
            continue;
        }
        // Background and fixed pattern for the whole row, then the star's share on the
        // pixels of its boxes (Poisson counts add, so drawing them after is exact).
        renderBackgroundRow(out, region.width, row_index + static_cast<std::size_t>(region.x), row, region.x, k, maps,
                            background, rng, round_up);
        if (!star_row)
            continue;
        for (int c = 0; c < region.width; ++c) {
            if (!row_in_box[static_cast<std::size_t>(c)])
                continue;
            const int col = region.x + c;
            const std::size_t i = row_index + static_cast<std::size_t>(col);
            const double response = k.fixed_pattern && maps ? maps->prnu[i] : prnu(col, row);
            const double adu = addSignalAdu(out[c], i, row_star_e[static_cast<std::size_t>(c)], response, k, rng,
                                            unit_normal);
            out[c] = static_cast<std::uint16_t>(std::clamp(adu, 0.0, k.adu_max));
        }
    }

    if (!detector_.shot_noise)
        return;
    // Hot pixels outside the star's box.
    const std::size_t first = static_cast<std::size_t>(region.y) * static_cast<std::size_t>(width_px_);
    const std::size_t last = static_cast<std::size_t>(region.y + region.height) * static_cast<std::size_t>(width_px_);
    for (auto it = std::lower_bound(hot_pixels_.begin(), hot_pixels_.end(), first);
         it != hot_pixels_.end() && *it < last; ++it) {
        const int r = static_cast<int>(*it / static_cast<std::size_t>(width_px_)) - region.y;
        const int c = static_cast<int>(*it % static_cast<std::size_t>(width_px_)) - region.x;
        if (c < 0 || c >= region.width || in_any_box(r, c))
            continue;
        std::uint16_t &px = pixels[static_cast<std::size_t>(r) * static_cast<std::size_t>(region.width) + c];
        px = static_cast<std::uint16_t>(std::clamp(addSignalAdu(px, *it, 0.0, 0.0, k, rng, unit_normal), 0.0, k.adu_max));
    }
}

} // namespace starbench::hal::sim
