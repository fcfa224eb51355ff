#include "ui/plots/sensitivity_curves.h"

#include <cmath>
#include <stdexcept>

namespace starbench::ui {
namespace {

void requireMagnitudes(const SensitivityResult &result, const char *what)
{
    if (result.magnitudes.empty())
        throw std::invalid_argument(std::string(what) + ": the sensitivity result has no magnitudes");
}

void addFinite(MagnitudeSeries &series, double magnitude, double value)
{
    if (!std::isfinite(value))
        return;
    series.magnitude.push_back(magnitude);
    series.value.push_back(value);
}

} // namespace

SensitivityDetectionCurve sensitivityDetectionCurve(const SensitivityResult &result)
{
    requireMagnitudes(result, "detection plot");
    SensitivityDetectionCurve curve;
    curve.detection_probability = result.detection_probability;
    curve.limiting_magnitude = result.limiting_magnitude;
    curve.interval_level = result.magnitudes.front().interval.level;
    for (const SensitivityAtMagnitude &m : result.magnitudes) {
        curve.magnitude.push_back(m.magnitude);
        curve.probability.push_back(m.detection_probability);
        curve.lower.push_back(m.interval.lower);
        curve.upper.push_back(m.interval.upper);
    }
    return curve;
}

SensitivityNeaCurves sensitivityNeaCurves(const SensitivityResult &result, NeaUnit unit)
{
    requireMagnitudes(result, "NEA plot");
    SensitivityNeaCurves curves;
    curves.unit = unit;
    const bool arcsec = unit == NeaUnit::Arcsec;
    const double scale = arcsec ? result.pixel_angle_arcsec : 1.0;
    for (const SensitivityAtMagnitude &m : result.magnitudes) {
        addFinite(curves.nea_x, m.magnitude, arcsec ? m.nea_x_arcsec : m.nea_x_px);
        addFinite(curves.nea_y, m.magnitude, arcsec ? m.nea_y_arcsec : m.nea_y_px);
        addFinite(curves.bound_x, m.magnitude, scale * m.bound_x_px);
        addFinite(curves.bound_y, m.magnitude, scale * m.bound_y_px);
    }
    return curves;
}

} // namespace starbench::ui
