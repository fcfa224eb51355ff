#include "core/campaign/analysis_options.h"

#include "core/campaign/campaign_checks.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>

namespace starbench {
namespace {

double parseDouble(const std::string &name, const std::string &text)
{
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception &) {
        used = 0;
    }
    if (used != text.size() || text.empty())
        throw std::invalid_argument("analysis option " + name + ": \"" + text + "\" is not a number");
    return value;
}

int parseInt(const std::string &name, const std::string &text)
{
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw std::invalid_argument("analysis option " + name + ": \"" + text + "\" is not an integer");
    return value;
}

bool parseBool(const std::string &name, const std::string &text)
{
    if (text == "true" || text == "1" || text == "on")
        return true;
    if (text == "false" || text == "0" || text == "off")
        return false;
    throw std::invalid_argument("analysis option " + name + ": \"" + text + "\" is not true or false");
}

void requireRange(const std::string &name, double value, double low, double high)
{
    if (!(value >= low && value <= high))
        throw std::invalid_argument("analysis option " + name + ": " + std::to_string(value) + " is outside ["
                                    + std::to_string(low) + ", " + std::to_string(high) + "]");
}

// A number that may be left out: "none" is NaN, anything else a number in [low, high].
double optionalNumber(const std::string &name, const std::string &text, double low, double high)
{
    if (text == "none")
        return std::numeric_limits<double>::quiet_NaN();
    const double value = parseDouble(name, text);
    requireRange(name, value, low, high);
    return value;
}

std::string optionalNumberText(double value)
{
    return std::isnan(value) ? std::string("none") : std::to_string(value);
}

struct OptionSlot {
    const char *name;
    std::function<void(AnalysisOptions &, const std::string &name, const std::string &value)> set;
    std::function<std::string(const AnalysisOptions &)> get;
};

const std::vector<OptionSlot> &optionSlots()
{
    auto level = [](double &target, const std::string &n, const std::string &v) {
        const double x = parseDouble(n, v);
        if (!(x > 0.0 && x < 1.0))
            throw std::invalid_argument("analysis option " + n + ": " + v + " is not in (0, 1)");
        target = x;
    };
    auto integer = [](int &target, const std::string &n, const std::string &v, int low, int high) {
        const int x = parseInt(n, v);
        requireRange(n, x, low, high);
        target = x;
    };
    // A tolerance of the motion checks, pixels per pixel of commanded motion.
    auto motion = [](double &target, const std::string &n, const std::string &v) {
        const double x = parseDouble(n, v);
        if (!(x > 0.0 && x <= 1.0))
            throw std::invalid_argument("analysis option " + n + ": " + v + " is not in (0, 1] px/px");
        target = x;
    };
    // A principal point's offset from the nominal camera's, px.
    auto offset = [](double &target, const std::string &n, const std::string &v) {
        const double x = parseDouble(n, v);
        requireRange(n, x, -1000.0, 1000.0);
        target = x;
    };
    auto reference = [](TableReference &target, const std::string &n, const std::string &v) {
        if (const std::optional<TableReference> named = kTableReferenceNames.find(v))
            target = *named;
        else
            throw std::invalid_argument("analysis option " + n + ": \"" + v
                                        + "\" is not readback (the table's recorded position) or commanded (the "
                                          "plan's angles)");
    };
    static const std::vector<OptionSlot> table{
        {"te.confidence_level", [=](AnalysisOptions &o, auto &n, auto &v) { level(o.te_single.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.te_single.confidence_level); }},
        {"te.equivalent_stars",
         [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.te_single.equivalent_star_count, n, v, 1, 1000); },
         [](const AnalysisOptions &o) { return std::to_string(o.te_single.equivalent_star_count); }},
        {"te.reference", [=](AnalysisOptions &o, auto &n, auto &v) { reference(o.te_reference, n, v); },
         [](const AnalysisOptions &o) { return std::string(tableReferenceName(o.te_reference)); }},
        {"te.readback_window",
         [=](AnalysisOptions &o, auto &n, auto &v) {
             integer(o.te_readback_window, n, v, 1, 1001);
             if (o.te_readback_window % 2 == 0)
                 throw std::invalid_argument("analysis option " + n + ": " + v + " is not odd (a centred window)");
         },
         [](const AnalysisOptions &o) { return std::to_string(o.te_readback_window); }},
        {"te_static.readback_window",
         [=](AnalysisOptions &o, auto &n, auto &v) {
             integer(o.te_static_readback_window, n, v, 1, 1001);
             if (o.te_static_readback_window % 2 == 0)
                 throw std::invalid_argument("analysis option " + n + ": " + v + " is not odd (a centred window)");
         },
         [](const AnalysisOptions &o) { return std::to_string(o.te_static_readback_window); }},
        {"te_static.polynomial_order",
         [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.te_static.polynomial_order, n, v, 0, 10); },
         [](const AnalysisOptions &o) { return std::to_string(o.te_static.polynomial_order); }},
        {"te_static.reference", [=](AnalysisOptions &o, auto &n, auto &v) { reference(o.te_static_reference, n, v); },
         [](const AnalysisOptions &o) { return std::string(tableReferenceName(o.te_static_reference)); }},
        {"te_static.confidence_level",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.te_static.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.te_static.confidence_level); }},
        {"hsfe.trend_order", [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.hsfe.trend_order, n, v, 0, 5); },
         [](const AnalysisOptions &o) { return std::to_string(o.hsfe.trend_order); }},
        {"hsfe.harmonics", [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.hsfe.harmonics, n, v, 1, 2); },
         [](const AnalysisOptions &o) { return std::to_string(o.hsfe.harmonics); }},
        {"hsfe.max_motion_error_px_per_px",
         [=](AnalysisOptions &o, auto &n, auto &v) { motion(o.hsfe.max_motion_error_px_per_px, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.hsfe.max_motion_error_px_per_px); }},
        {"hsfe.reference", [=](AnalysisOptions &o, auto &n, auto &v) { reference(o.hsfe_reference, n, v); },
         [](const AnalysisOptions &o) { return std::string(tableReferenceName(o.hsfe_reference)); }},
        {"hsfe.confidence_level", [=](AnalysisOptions &o, auto &n, auto &v) { level(o.hsfe.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.hsfe.confidence_level); }},
        {"lsfe.surface_order", [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.lsfe.surface_order, n, v, 1, 6); },
         [](const AnalysisOptions &o) { return std::to_string(o.lsfe.surface_order); }},
        {"lsfe.estimate_camera",
         [](AnalysisOptions &o, auto &n, auto &v) { o.lsfe.estimate_camera = parseBool(n, v); },
         [](const AnalysisOptions &o) { return std::string(o.lsfe.estimate_camera ? "true" : "false"); }},
        {"lsfe.principal_point",
         [](AnalysisOptions &o, auto &n, auto &v) {
             try {
                 o.lsfe.calibration.principal_point = principalPointModeFromName(v);
             } catch (const std::invalid_argument &e) {
                 throw std::invalid_argument("analysis option " + n + ": " + e.what());
             }
         },
         [](const AnalysisOptions &o) { return std::string(principalPointModeName(o.lsfe.calibration.principal_point)); }},
        {"lsfe.principal_point_offset_x_px",
         [=](AnalysisOptions &o, auto &n, auto &v) { offset(o.lsfe.principal_point_offset_px.x(), n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.lsfe.principal_point_offset_px.x()); }},
        {"lsfe.principal_point_offset_y_px",
         [=](AnalysisOptions &o, auto &n, auto &v) { offset(o.lsfe.principal_point_offset_px.y(), n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.lsfe.principal_point_offset_px.y()); }},
        {"lsfe.max_motion_error_px_per_px",
         [=](AnalysisOptions &o, auto &n, auto &v) { motion(o.lsfe.max_motion_error_px_per_px, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.lsfe.max_motion_error_px_per_px); }},
        {"lsfe.reference", [=](AnalysisOptions &o, auto &n, auto &v) { reference(o.lsfe_reference, n, v); },
         [](const AnalysisOptions &o) { return std::string(tableReferenceName(o.lsfe_reference)); }},
        {"lsfe.confidence_level", [=](AnalysisOptions &o, auto &n, auto &v) { level(o.lsfe.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.lsfe.confidence_level); }},
        {"parts.min_valid_share",
         [](AnalysisOptions &o, auto &n, auto &v) {
             const double x = parseDouble(n, v);
             requireRange(n, x, 0.0, 1.0);
             o.min_valid_share = x;
         },
         [](const AnalysisOptions &o) { return std::to_string(o.min_valid_share); }},
        {"combination.convention",
         [](AnalysisOptions &o, auto &n, auto &v) {
             if (const std::optional<CombinationConvention> named = kCombinationConventionNames.find(v))
                 o.combination_convention = *named;
             else
                 throw std::invalid_argument("analysis option " + n + ": \"" + v
                                             + "\" is not 3sigma (every term at 3 sigma) or paper (the paper's "
                                               "1-sigma LSFE with 3-sigma TE and HSFE)");
         },
         [](const AnalysisOptions &o) { return std::string(combinationConventionName(o.combination_convention)); }},
        {"combination.star_layout",
         [](AnalysisOptions &o, auto &, auto &v) {
             if (v == "uniform")
                 o.star_layout = StarLayout{};
             else
                 o.star_layout = readStarLayoutFile(v);
         },
         [](const AnalysisOptions &o) {
             return o.star_layout.source == StarLayoutSource::Uniform ? std::string("uniform") : o.star_layout.path;
         }},
        {"combination.stars",
         [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.combination_star_count, n, v, 2, 1000); },
         [](const AnalysisOptions &o) { return std::to_string(o.combination_star_count); }},
        {"drift.remove_lsfe", [](AnalysisOptions &o, auto &n, auto &v) { o.drift.remove_lsfe = parseBool(n, v); },
         [](const AnalysisOptions &o) { return std::string(o.drift.remove_lsfe ? "true" : "false"); }},
        {"drift.remove_hsfe", [](AnalysisOptions &o, auto &n, auto &v) { o.drift.remove_hsfe = parseBool(n, v); },
         [](const AnalysisOptions &o) { return std::string(o.drift.remove_hsfe ? "true" : "false"); }},
        {"drift.max_temperature_range_c",
         [](AnalysisOptions &o, auto &n, auto &v) {
             const double x = parseDouble(n, v);
             requireRange(n, x, 0.0, 100.0);
             o.drift.max_temperature_range_c = x;
         },
         [](const AnalysisOptions &o) { return std::to_string(o.drift.max_temperature_range_c); }},
        {"drift.max_residual_time_correlation",
         [](AnalysisOptions &o, auto &n, auto &v) {
             const double x = parseDouble(n, v);
             requireRange(n, x, 0.0, 1.0);
             o.drift.max_residual_time_correlation = x;
         },
         [](const AnalysisOptions &o) { return std::to_string(o.drift.max_residual_time_correlation); }},
        {"sensitivity.detection_probability",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.sensitivity.detection_probability, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.sensitivity.detection_probability); }},
        {"sensitivity.confidence_level",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.sensitivity.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.sensitivity.confidence_level); }},
        // "none" (the default): not given, so no bound is computed.
        {"sensitivity.psf_sigma_px", [](AnalysisOptions &o, auto &n, auto &v) {
             o.sensitivity.noise.psf_sigma_px = optionalNumber(n, v, 0.05, 100.0);
         },
         [](const AnalysisOptions &o) { return optionalNumberText(o.sensitivity.noise.psf_sigma_px); }},
        {"sensitivity.pixel_noise_e", [](AnalysisOptions &o, auto &n, auto &v) {
             o.sensitivity.noise.pixel_noise_e = optionalNumber(n, v, 0.0, 1e6);
         },
         [](const AnalysisOptions &o) { return optionalNumberText(o.sensitivity.noise.pixel_noise_e); }},
        {"sensitivity.gain_e_per_adu", [](AnalysisOptions &o, auto &n, auto &v) {
             const double x = parseDouble(n, v);
             requireRange(n, x, 1e-3, 1e3);
             o.sensitivity.noise.gain_e_per_adu = x;
         },
         [](const AnalysisOptions &o) { return std::to_string(o.sensitivity.noise.gain_e_per_adu); }},
        {"rate.tracking_threshold",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.rate.tracking_threshold, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.rate.tracking_threshold); }},
        {"rate.confidence_level",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.rate.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.rate.confidence_level); }},
        {"sensitivity.window_px",
         [=](AnalysisOptions &o, auto &n, auto &v) { integer(o.sensitivity.noise.window_px, n, v, 3, 4096); },
         [](const AnalysisOptions &o) { return std::to_string(o.sensitivity.noise.window_px); }},
        {"thermal.confidence_level",
         [=](AnalysisOptions &o, auto &n, auto &v) { level(o.thermal.confidence_level, n, v); },
         [](const AnalysisOptions &o) { return std::to_string(o.thermal.confidence_level); }},
        {"thermal.same_temperature_c", [](AnalysisOptions &o, auto &n, auto &v) {
             const double x = parseDouble(n, v);
             requireRange(n, x, 0.0, 10.0);
             o.thermal.same_temperature_c = x;
         },
         [](const AnalysisOptions &o) { return std::to_string(o.thermal.same_temperature_c); }},
    };
    return table;
}

} // namespace

void applyAnalysisOption(AnalysisOptions &options, const std::string &assignment)
{
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("analysis option \"" + assignment + "\": expected name=value");
    const std::string name = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    for (const OptionSlot &slot : optionSlots()) {
        if (name == slot.name) {
            slot.set(options, name, value);
            return;
        }
    }
    std::string known;
    for (const OptionSlot &slot : optionSlots())
        known += (known.empty() ? "" : ", ") + std::string(slot.name);
    throw std::invalid_argument("unknown analysis option \"" + name + "\" (known: " + known + ")");
}

std::vector<std::pair<std::string, std::string>> describeAnalysisOptions(const AnalysisOptions &options)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const OptionSlot &slot : optionSlots())
        out.emplace_back(slot.name, slot.get(options));
    return out;
}

} // namespace starbench
