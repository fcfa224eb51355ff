#include "core/analysis/sensitivity.h"

#include "core/spots/cramer_rao.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace starbench {
namespace {

std::string text(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

// Magnitudes of one ladder step compared to a micro-magnitude: a plan's 2 + k * 0.5 is
// the same rung at every position.
long long rungKey(double magnitude)
{
    return std::llround(magnitude * 1e6);
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct PositionSpread {
    int samples = 0;
    double mean_x = 0.0, mean_y = 0.0;
    double var_x = 0.0, var_y = 0.0;  // unbiased
};

PositionSpread spreadOf(const std::vector<const SensitivityCapture *> &captures)
{
    PositionSpread s;
    for (const SensitivityCapture *c : captures) {
        s.mean_x += c->x_px;
        s.mean_y += c->y_px;
    }
    s.samples = static_cast<int>(captures.size());
    if (s.samples == 0)
        return s;
    s.mean_x /= s.samples;
    s.mean_y /= s.samples;
    if (s.samples < 2)
        return s;
    for (const SensitivityCapture *c : captures) {
        s.var_x += (c->x_px - s.mean_x) * (c->x_px - s.mean_x);
        s.var_y += (c->y_px - s.mean_y) * (c->y_px - s.mean_y);
    }
    s.var_x /= s.samples - 1;
    s.var_y /= s.samples - 1;
    return s;
}

void validate(const std::vector<SensitivityStep> &steps, double pixel_angle_arcsec, const SensitivityOptions &o)
{
    if (steps.empty())
        throw std::invalid_argument("sensitivity: no steps to analyse");
    for (const SensitivityStep &step : steps) {
        if (!std::isfinite(step.magnitude))
            throw std::invalid_argument("sensitivity: a step's magnitude must be finite, got " + text(step.magnitude));
        if (step.captures.empty())
            throw std::invalid_argument("sensitivity: the step at magnitude " + text(step.magnitude)
                                        + ", position " + std::to_string(step.position) + " has no captures");
    }
    if (!(pixel_angle_arcsec > 0.0) || !std::isfinite(pixel_angle_arcsec))
        throw std::invalid_argument("sensitivity: the pixel angle must be positive, got " + text(pixel_angle_arcsec));
    if (!(o.detection_probability > 0.0 && o.detection_probability < 1.0))
        throw std::invalid_argument("sensitivity.detection_probability must be in (0, 1), got "
                                    + text(o.detection_probability));
    if (!(o.confidence_level > 0.0 && o.confidence_level < 1.0))
        throw std::invalid_argument("sensitivity.confidence_level must be in (0, 1), got " + text(o.confidence_level));
    if (!(o.noise.gain_e_per_adu > 0.0) || !std::isfinite(o.noise.gain_e_per_adu))
        throw std::invalid_argument("sensitivity.gain_e_per_adu must be positive, got " + text(o.noise.gain_e_per_adu));
    if (o.noise.window_px < 3)
        throw std::invalid_argument("sensitivity.window_px must be at least 3, got " + std::to_string(o.noise.window_px));
    if (!std::isnan(o.noise.psf_sigma_px) && !(o.noise.psf_sigma_px > 0.0 && std::isfinite(o.noise.psf_sigma_px)))
        throw std::invalid_argument("sensitivity.psf_sigma_px must be positive, got " + text(o.noise.psf_sigma_px));
    if (!std::isnan(o.noise.pixel_noise_e) && !(o.noise.pixel_noise_e >= 0.0 && std::isfinite(o.noise.pixel_noise_e)))
        throw std::invalid_argument("sensitivity.pixel_noise_e must be zero or positive, got "
                                    + text(o.noise.pixel_noise_e));
}

// The first fall below `level`, brightest first (magnitudes ascending).
void findLimit(SensitivityResult &r)
{
    const double level = r.detection_probability;
    const auto &m = r.magnitudes;
    if (m.front().detection_probability < level) {
        r.limiting_note = "detection is below " + text(level) + " already at the brightest magnitude, "
                          + text(m.front().magnitude) + ": the limiting magnitude is brighter than the ladder";
        return;
    }
    for (std::size_t k = 0; k + 1 < m.size(); ++k) {
        const double p0 = m[k].detection_probability, p1 = m[k + 1].detection_probability;
        if (p0 >= level && p1 < level) {
            const double t = (p0 - level) / (p0 - p1);
            r.limiting_magnitude = m[k].magnitude + t * (m[k + 1].magnitude - m[k].magnitude);
            r.limiting_note = "interpolated between magnitude " + text(m[k].magnitude) + " (" + text(p0) + ") and "
                              + text(m[k + 1].magnitude) + " (" + text(p1) + ")";
            return;
        }
    }
    r.limiting_note = "detection stays at or above " + text(level) + " down to the faintest magnitude, "
                      + text(m.back().magnitude) + ": the limiting magnitude is fainter than the ladder";
}

} // namespace

ConfidenceInterval wilsonInterval(int successes, int trials, double level)
{
    if (trials < 1)
        throw std::invalid_argument("Wilson interval: at least one trial is needed, got " + std::to_string(trials));
    if (successes < 0 || successes > trials)
        throw std::invalid_argument("Wilson interval: successes must be in 0.." + std::to_string(trials) + ", got "
                                    + std::to_string(successes));
    if (!(level > 0.0 && level < 1.0))
        throw std::invalid_argument("Wilson interval: the level must be in (0, 1), got " + text(level));
    const double z = normalQuantile(0.5 * (1.0 + level));
    const double n = trials;
    const double p = successes / n;
    const double z2n = z * z / n;
    const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
    const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half), level};
}

SensitivityResult analyseSensitivity(const std::vector<SensitivityStep> &steps, double pixel_angle_arcsec,
                                     const SensitivityOptions &options)
{
    validate(steps, pixel_angle_arcsec, options);
    SensitivityResult result;
    result.pixel_angle_arcsec = pixel_angle_arcsec;
    result.detection_probability = options.detection_probability;

    // rung -> position -> its detected, unsaturated captures (and the rung's counts).
    std::map<long long, std::map<int, std::vector<const SensitivityCapture *>>> usable;
    std::map<long long, SensitivityAtMagnitude> rungs;
    std::map<long long, std::vector<double>> energies;
    std::map<int, bool> positions;
    for (const SensitivityStep &step : steps) {
        const long long key = rungKey(step.magnitude);
        SensitivityAtMagnitude &rung = rungs[key];
        rung.magnitude = step.magnitude;
        positions[step.position] = true;
        auto &at_position = usable[key][step.position];
        for (const SensitivityCapture &c : step.captures) {
            ++rung.trials;
            if (!c.detected || !std::isfinite(c.x_px) || !std::isfinite(c.y_px))
                continue;
            ++rung.detected;
            if (c.saturated) {
                ++rung.saturated;
                continue;
            }
            at_position.push_back(&c);
            energies[key].push_back(c.energy_adu);
        }
    }
    result.positions = static_cast<int>(positions.size());

    // The flux reference: the brightest rung seen whole and unsaturated.
    for (const auto &[key, rung] : rungs) {
        if (rung.detected == rung.trials && rung.saturated == 0 && !energies[key].empty()) {
            result.reference_magnitude = rung.magnitude;
            result.reference_electrons = options.noise.gain_e_per_adu * median(energies[key]);
            break;
        }
    }
    const bool with_bound = !std::isnan(options.noise.psf_sigma_px) && !std::isnan(options.noise.pixel_noise_e)
                            && std::isfinite(result.reference_electrons) && result.reference_electrons > 0.0;
    if (std::isnan(options.noise.psf_sigma_px) || std::isnan(options.noise.pixel_noise_e))
        result.notes.push_back("sensitivity: no Cramer-Rao bound (set sensitivity.psf_sigma_px and "
                               "sensitivity.pixel_noise_e to the sensor's PSF width and pixel noise)");
    else if (!with_bound)
        result.notes.push_back("sensitivity: no Cramer-Rao bound (no magnitude with every capture detected and none "
                               "saturated to take the star's flux from)");

    for (auto &[key, rung] : rungs) {
        rung.detection_probability = static_cast<double>(rung.detected) / rung.trials;
        rung.interval = wilsonInterval(rung.detected, rung.trials, options.confidence_level);
        if (with_bound)
            rung.electrons = result.reference_electrons * std::pow(10.0, -0.4 * (rung.magnitude - result.reference_magnitude));
        double sum_x = 0.0, sum_y = 0.0, dof = 0.0, bound_x = 0.0, bound_y = 0.0;
        for (const auto &[position, captures] : usable[key]) {
            const PositionSpread s = spreadOf(captures);
            if (s.samples < 2)
                continue;
            const double w = s.samples - 1;
            sum_x += w * s.var_x;
            sum_y += w * s.var_y;
            dof += w;
            if (with_bound) {
                const PsfModel psf{options.noise.psf_sigma_px, rung.electrons,
                                   options.noise.pixel_noise_e * options.noise.pixel_noise_e, 0.0,
                                   options.noise.gain_e_per_adu};
                const CentroidBound b = centroidCramerRaoBound(psf, s.mean_x, s.mean_y, options.noise.window_px);
                bound_x += w * b.sigma_x_px * b.sigma_x_px;
                bound_y += w * b.sigma_y_px * b.sigma_y_px;
            }
        }
        rung.nea_degrees_of_freedom = dof;
        if (dof > 0.0) {
            rung.nea_x_px = std::sqrt(sum_x / dof);
            rung.nea_y_px = std::sqrt(sum_y / dof);
            rung.nea_x_arcsec = rung.nea_x_px * pixel_angle_arcsec;
            rung.nea_y_arcsec = rung.nea_y_px * pixel_angle_arcsec;
            if (with_bound) {
                rung.bound_x_px = std::sqrt(bound_x / dof);
                rung.bound_y_px = std::sqrt(bound_y / dof);
            }
        }
        if (rung.saturated > 0)
            result.notes.push_back("sensitivity: " + std::to_string(rung.saturated) + " saturated captures at magnitude "
                                   + text(rung.magnitude) + " left out of its NEA");
        result.magnitudes.push_back(rung);
    }
    findLimit(result);
    return result;
}

} // namespace starbench
