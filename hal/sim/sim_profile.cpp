#include "hal/sim/sim_profile.h"

#include "core/json/json_reader.h"

#include <QJsonValue>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace starbench::hal::sim {
namespace {

// Where a key's value lives in SimConfig: numbers as double&, integers as int&, and so on.
struct Field {
    ProfileKey key;
    std::function<double *(SimConfig &)> number;
    std::function<int *(SimConfig &)> integer;
    std::function<bool *(SimConfig &)> boolean;
    std::function<std::uint64_t *(SimConfig &)> seed;
};

Field num(std::string key, double lo, double hi, std::function<double *(SimConfig &)> at)
{
    return {{std::move(key), "number", lo, hi}, std::move(at), {}, {}, {}};
}
Field integer(std::string key, double lo, double hi, std::function<int *(SimConfig &)> at)
{
    return {{std::move(key), "integer", lo, hi}, {}, std::move(at), {}, {}};
}
Field flag(std::string key, std::function<bool *(SimConfig &)> at)
{
    return {{std::move(key), "boolean", 0, 1}, {}, {}, std::move(at), {}};
}

const std::vector<Field> &fields()
{
    static const std::vector<Field> all = {
        num("optics.field_of_view_deg", 0.1, 120.0, [](SimConfig &c) { return &c.optics.field_of_view_deg; }),
        integer("optics.width_px", 16, 16384, [](SimConfig &c) { return &c.optics.width_px; }),
        integer("optics.height_px", 16, 16384, [](SimConfig &c) { return &c.optics.height_px; }),
        num("optics.principal_offset_x_px", -500.0, 500.0, [](SimConfig &c) { return &c.optics.principal_offset_x_px; }),
        num("optics.principal_offset_y_px", -500.0, 500.0, [](SimConfig &c) { return &c.optics.principal_offset_y_px; }),
        num("optics.distortion_k1", -1.0, 1.0, [](SimConfig &c) { return &c.optics.distortion_k1; }),
        num("optics.distortion_k2", -1.0, 1.0, [](SimConfig &c) { return &c.optics.distortion_k2; }),
        num("optics.distortion_k3", -1.0, 1.0, [](SimConfig &c) { return &c.optics.distortion_k3; }),
        num("optics.distortion_p1", -0.1, 0.1, [](SimConfig &c) { return &c.optics.distortion_p1; }),
        num("optics.distortion_p2", -0.1, 0.1, [](SimConfig &c) { return &c.optics.distortion_p2; }),
        num("mounting.about_x_arcsec", -3600.0, 3600.0, [](SimConfig &c) { return &c.mounting.about_x_arcsec; }),
        num("mounting.about_y_arcsec", -3600.0, 3600.0, [](SimConfig &c) { return &c.mounting.about_y_arcsec; }),
        num("mounting.about_z_arcsec", -3600.0, 3600.0, [](SimConfig &c) { return &c.mounting.about_z_arcsec; }),
        num("optics.thermal_shift_x_px_per_c", -10.0, 10.0, [](SimConfig &c) { return &c.optics.thermal_shift_x_px_per_c; }),
        num("optics.thermal_shift_y_px_per_c", -10.0, 10.0, [](SimConfig &c) { return &c.optics.thermal_shift_y_px_per_c; }),
        num("optics.thermal_reference_c", -100.0, 100.0, [](SimConfig &c) { return &c.optics.thermal_reference_c; }),
        num("optics.thermal_hysteresis_x_px", -100.0, 100.0, [](SimConfig &c) { return &c.optics.thermal_hysteresis_x_px; }),
        num("optics.thermal_hysteresis_y_px", -100.0, 100.0, [](SimConfig &c) { return &c.optics.thermal_hysteresis_y_px; }),
        num("spot.psf_sigma_x_px", 0.1, 20.0, [](SimConfig &c) { return &c.spot.psf_sigma_x_px; }),
        num("spot.psf_sigma_y_px", 0.1, 20.0, [](SimConfig &c) { return &c.spot.psf_sigma_y_px; }),
        num("spot.defocus_sigma_px", 0.0, 50.0, [](SimConfig &c) { return &c.spot.defocus_sigma_px; }),
        num("spot.mag6_photon_rate_per_s", 0.0, 1e10, [](SimConfig &c) { return &c.spot.mag6_photon_rate_per_s; }),
        num("detector.quantum_efficiency", 0.0, 1.0, [](SimConfig &c) { return &c.detector.quantum_efficiency; }),
        num("detector.fill_factor", 0.01, 1.0, [](SimConfig &c) { return &c.detector.fill_factor; }),
        num("detector.prnu_pct", 0.0, 50.0, [](SimConfig &c) { return &c.detector.prnu_pct; }),
        num("detector.dsnu_pct", 0.0, 1000.0, [](SimConfig &c) { return &c.detector.dsnu_pct; }),
        num("detector.hot_pixel_fraction", 0.0, 0.01, [](SimConfig &c) { return &c.detector.hot_pixel_fraction; }),
        num("detector.hot_pixel_dark_e_per_s", 0.0, 1e7, [](SimConfig &c) { return &c.detector.hot_pixel_dark_e_per_s; }),
        num("detector.read_noise_e", 0.0, 1000.0, [](SimConfig &c) { return &c.detector.read_noise_e; }),
        num("detector.background_e_per_s", 0.0, 1e7, [](SimConfig &c) { return &c.detector.background_e_per_s; }),
        num("detector.dark_current_e_per_s", 0.0, 1e6, [](SimConfig &c) { return &c.detector.dark_current_e_per_s; }),
        num("detector.dark_reference_c", -100.0, 100.0, [](SimConfig &c) { return &c.detector.dark_reference_c; }),
        num("detector.dark_doubling_c", 0.5, 50.0, [](SimConfig &c) { return &c.detector.dark_doubling_c; }),
        num("detector.gain_e_per_adu", 0.01, 1000.0, [](SimConfig &c) { return &c.detector.gain_e_per_adu; }),
        num("detector.bias_adu", 0.0, 60000.0, [](SimConfig &c) { return &c.detector.bias_adu; }),
        integer("detector.adc_bits", 8, 16, [](SimConfig &c) { return &c.detector.adc_bits; }),
        num("detector.full_well_e", 1.0, 1e7, [](SimConfig &c) { return &c.detector.full_well_e; }),
        flag("detector.shot_noise", [](SimConfig &c) { return &c.detector.shot_noise; }),
        num("turntable.max_speed_deg_s", 1e-3, 360.0, [](SimConfig &c) { return &c.turntable.max_speed_deg_s; }),
        num("turntable.acceleration_deg_s2", 1e-3, 3600.0, [](SimConfig &c) { return &c.turntable.acceleration_deg_s2; }),
        num("turntable.jitter_rms_arcsec", 0.0, 3600.0, [](SimConfig &c) { return &c.turntable.jitter_rms_arcsec; }),
        num("turntable.settle_amplitude_arcsec", 0.0, 3600.0, [](SimConfig &c) { return &c.turntable.settle_amplitude_arcsec; }),
        num("turntable.settle_time_constant_s", 1e-4, 60.0, [](SimConfig &c) { return &c.turntable.settle_time_constant_s; }),
        num("turntable.settle_frequency_hz", 0.0, 1000.0, [](SimConfig &c) { return &c.turntable.settle_frequency_hz; }),
        num("turntable.wander_rms_arcsec", 0.0, 3600.0, [](SimConfig &c) { return &c.turntable.wander_rms_arcsec; }),
        num("turntable.wander_correlation_time_s", 1e-3, 1e7, [](SimConfig &c) { return &c.turntable.wander_correlation_time_s; }),
        flag("turntable.exposure_latch", [](SimConfig &c) { return &c.turntable.exposure_latch; }),
        num("turntable.limits.rotation_min_deg", -180.0, 180.0, [](SimConfig &c) { return &c.turntable.limits.rotation_min_deg; }),
        num("turntable.limits.rotation_max_deg", -180.0, 180.0, [](SimConfig &c) { return &c.turntable.limits.rotation_max_deg; }),
        num("turntable.limits.tilt_min_deg", -90.0, 90.0, [](SimConfig &c) { return &c.turntable.limits.tilt_min_deg; }),
        num("turntable.limits.tilt_max_deg", -90.0, 90.0, [](SimConfig &c) { return &c.turntable.limits.tilt_max_deg; }),
        num("turntable.hard_limits.rotation_min_deg", -360.0, 360.0, [](SimConfig &c) { return &c.turntable.hard_limits.rotation_min_deg; }),
        num("turntable.hard_limits.rotation_max_deg", -360.0, 360.0, [](SimConfig &c) { return &c.turntable.hard_limits.rotation_max_deg; }),
        num("turntable.hard_limits.tilt_min_deg", -180.0, 180.0, [](SimConfig &c) { return &c.turntable.hard_limits.tilt_min_deg; }),
        num("turntable.hard_limits.tilt_max_deg", -180.0, 180.0, [](SimConfig &c) { return &c.turntable.hard_limits.tilt_max_deg; }),
        num("environment.lab_temperature_c", -50.0, 80.0, [](SimConfig &c) { return &c.environment.lab_temperature_c; }),
        num("environment.temperature_drift_c", 0.0, 50.0, [](SimConfig &c) { return &c.environment.temperature_drift_c; }),
        num("environment.drift_period_s", 1.0, 1e7, [](SimConfig &c) { return &c.environment.drift_period_s; }),
        num("environment.relative_humidity_pct", 0.0, 100.0, [](SimConfig &c) { return &c.environment.relative_humidity_pct; }),
        num("environment.humidity_drift_pct", 0.0, 50.0, [](SimConfig &c) { return &c.environment.humidity_drift_pct; }),
        num("environment.humidity_drift_period_s", 1.0, 1e7, [](SimConfig &c) { return &c.environment.humidity_drift_period_s; }),
        num("environment.pressure_hpa", 100.0, 1200.0, [](SimConfig &c) { return &c.environment.pressure_hpa; }),
        num("environment.pressure_drift_hpa", 0.0, 100.0, [](SimConfig &c) { return &c.environment.pressure_drift_hpa; }),
        num("environment.pressure_drift_period_s", 1.0, 1e7, [](SimConfig &c) { return &c.environment.pressure_drift_period_s; }),
        num("environment.sensor_above_lab_c", -50.0, 50.0, [](SimConfig &c) { return &c.environment.sensor_above_lab_c; }),
        num("environment.sensor_time_constant_s", 0.0, 1e6, [](SimConfig &c) { return &c.environment.sensor_time_constant_s; }),
        num("environment.chamber_time_constant_s", 0.0, 1e6, [](SimConfig &c) { return &c.environment.chamber_time_constant_s; }),
        num("environment.chamber_min_c", -100.0, 200.0, [](SimConfig &c) { return &c.environment.chamber_min_c; }),
        num("environment.chamber_max_c", -100.0, 200.0, [](SimConfig &c) { return &c.environment.chamber_max_c; }),
        flag("faults.turntable_stall", [](SimConfig &c) { return &c.faults.turntable_stall; }),
        flag("faults.turntable_following_error", [](SimConfig &c) { return &c.faults.turntable_following_error; }),
        flag("faults.turntable_limit_hit", [](SimConfig &c) { return &c.faults.turntable_limit_hit; }),
        num("faults.move_fault_fraction", 0.0, 1.0, [](SimConfig &c) { return &c.faults.move_fault_fraction; }),
        flag("faults.turntable_no_response", [](SimConfig &c) { return &c.faults.turntable_no_response; }),
        flag("faults.turntable_freeze", [](SimConfig &c) { return &c.faults.turntable_freeze; }),
        integer("faults.turntable_comm_loss_after", 0, 1e9, [](SimConfig &c) { return &c.faults.turntable_comm_loss_after; }),
        integer("faults.sensor_drop_every", 0, 1e9, [](SimConfig &c) { return &c.faults.sensor_drop_every; }),
        flag("faults.sensor_stuck", [](SimConfig &c) { return &c.faults.sensor_stuck; }),
        flag("faults.sensor_saturate", [](SimConfig &c) { return &c.faults.sensor_saturate; }),
        flag("faults.lamp_failure", [](SimConfig &c) { return &c.faults.lamp_failure; }),
        flag("faults.environment_out_of_range", [](SimConfig &c) { return &c.faults.environment_out_of_range; }),
        integer("pattern.star_count", 2, 200, [](SimConfig &c) { return &c.pattern.star_count; }),
        num("pattern.magnitude", -2.0, 12.0, [](SimConfig &c) { return &c.pattern.magnitude; }),
        num("pattern.outer_ring_fraction", 0.05, 1.0, [](SimConfig &c) { return &c.pattern.outer_ring_fraction; }),
        num("pattern.inner_ring_fraction", 0.01, 0.99, [](SimConfig &c) { return &c.pattern.inner_ring_fraction; }),
        num("attitude_rate_hz", 0.01, 100.0, [](SimConfig &c) { return &c.attitude_rate_hz; }),
        num("exposure_ms", 1e-3, 1e4, [](SimConfig &c) { return &c.exposure_ms; }),
        num("star_magnitude", -2.0, 12.0, [](SimConfig &c) { return &c.star_magnitude; }),
        num("star_magnitude_min", -2.0, 12.0, [](SimConfig &c) { return &c.star_magnitude_min; }),
        num("star_magnitude_max", -2.0, 12.0, [](SimConfig &c) { return &c.star_magnitude_max; }),
        num("timing.time_tag_latency_ms", -1000.0, 1000.0, [](SimConfig &c) { return &c.timing.time_tag_latency_ms; }),
        {{"seed", "integer", 0, 9007199254740992.0}, {}, {}, {}, [](SimConfig &c) { return &c.seed; }},
    };
    return all;
}

const Field *findField(const std::string &key)
{
    for (const Field &f : fields())
        if (f.key.key == key)
            return &f;
    return nullptr;
}

constexpr const char *kUnknownKeyExpected = "a parameter of the profile (`starbench profile show default` lists them all)";

json::Range rangeOf(const Field &f)
{
    return json::Range::between(f.key.min_value, f.key.max_value);
}

// What a key accepts, as a message names it: "true or false", "a number in 0.1 .. 120".
std::string expectedOf(const Field &f)
{
    if (f.boolean)
        return "true or false";
    return std::string(f.number ? "a number " : "a whole number ") + rangeOf(f).describe();
}

// A value that is valid alone but leaves the profile inconsistent, at `path`.
struct Inconsistency {
    std::string path;
    std::string expected;
    std::string got;
};

std::optional<Inconsistency> inconsistencyOf(const SimConfig &c)
{
    // Each pair of limits must have min < max.
    const auto limits = [](const TurntableLimits &l, const std::string &prefix) -> std::optional<Inconsistency> {
        for (const auto &[axis, min_deg, max_deg] : {std::tuple{"rotation", l.rotation_min_deg, l.rotation_max_deg},
                                                     std::tuple{"tilt", l.tilt_min_deg, l.tilt_max_deg}})
            if (!(min_deg < max_deg))
                return Inconsistency{prefix + axis + "_min_deg",
                                     "a number below " + prefix + axis + "_max_deg " + json::formatNumber(max_deg)
                                         + " (limits have min < max)",
                                     json::formatNumber(min_deg)};
        return std::nullopt;
    };
    if (auto soft = limits(c.turntable.limits, "turntable.limits."))
        return soft;
    if (auto hard = limits(c.turntable.hard_limits, "turntable.hard_limits."))
        return hard;
    if (!(c.star_magnitude_min < c.star_magnitude_max))
        return Inconsistency{"star_magnitude_min",
                             "a number below star_magnitude_max " + json::formatNumber(c.star_magnitude_max)
                                 + " (the range has min < max)",
                             json::formatNumber(c.star_magnitude_min)};
    const double adc_max = std::exp2(c.detector.adc_bits) - 1.0;
    if (c.detector.bias_adu >= adc_max)
        return Inconsistency{"detector.bias_adu",
                             "a number below the ADC range " + json::formatNumber(adc_max) + " (detector.adc_bits "
                                 + std::to_string(c.detector.adc_bits) + ")",
                             json::formatNumber(c.detector.bias_adu)};
    return std::nullopt;
}

// Reads the keys of one object of a profile file (its dotted `prefix`), each checked for
// its type and range by core/json's reader.
void readObject(SimConfig &config, json::JsonObjectReader &r, const std::string &prefix)
{
    for (const QString &name : r.raw().keys()) {
        const std::string key = name.toStdString();
        if (prefix.empty() && (key == "profile" || key == "description"))
            continue;  // read by parseProfile
        const std::string dotted = prefix + key;
        if (r.raw().value(name).isObject()) {
            json::JsonObjectReader child = r.object(key);
            readObject(config, child, dotted + ".");
            continue;
        }
        const Field *f = findField(dotted);
        if (!f)
            r.fail(key, kUnknownKeyExpected, "an unknown key");
        if (f->boolean)
            *f->boolean(config) = r.boolean(key);
        else if (f->number)
            *f->number(config) = r.number(key, rangeOf(*f));
        else if (f->integer)
            *f->integer(config) = r.integer(key, rangeOf(*f));
        else
            *f->seed(config) = r.unsignedInteger(key);
    }
}

SimProfile profileFrom(json::JsonObjectReader root, const std::string &source)
{
    SimProfile profile;
    profile.name = root.optionalString("profile").value_or(source);
    profile.description = root.optionalString("description").value_or("");
    readObject(profile.config, root, "");
    if (const std::optional<Inconsistency> bad = inconsistencyOf(profile.config))
        throw json::JsonFieldError(source, bad->path, bad->expected, bad->got);
    return profile;
}

void insertAt(QJsonObject &root, const std::string &dotted, const QJsonValue &value)
{
    const auto dot = dotted.find('.');
    if (dot == std::string::npos) {
        root.insert(QString::fromStdString(dotted), value);
        return;
    }
    const QString head = QString::fromStdString(dotted.substr(0, dot));
    QJsonObject child = root.value(head).toObject();
    insertAt(child, dotted.substr(dot + 1), value);
    root.insert(head, child);
}

} // namespace

const std::vector<ProfileKey> &profileKeys()
{
    static const std::vector<ProfileKey> keys = [] {
        std::vector<ProfileKey> out;
        for (const Field &f : fields())
            out.push_back(f.key);
        return out;
    }();
    return keys;
}

SimProfile parseProfile(const QByteArray &json, const std::string &source)
{
    return profileFrom(json::parseJsonObject(std::string_view(json.constData(), std::size_t(json.size())), source),
                       source);
}

SimProfile readProfileFile(const std::string &path)
{
    return profileFrom(json::readJsonObjectFile(path, "profile file", path), path);
}

OverrideError::OverrideError(OverrideProblem problem, std::string key, std::string value, std::string path,
                             std::string expected, std::string got)
    : std::invalid_argument("--set: " + detailOf(problem, key, value, path, expected, got)), problem_(problem),
      key_(std::move(key)), value_(std::move(value)), path_(std::move(path)), expected_(std::move(expected)),
      got_(std::move(got)), detail_(std::string(what()).substr(std::string("--set: ").size()))
{
}

std::string OverrideError::detailOf(OverrideProblem problem, const std::string &key, const std::string &value,
                                    const std::string &path, const std::string &expected, const std::string &got)
{
    // An inconsistency may name another key only: say which override caused it.
    const std::string cause = problem == OverrideProblem::Inconsistent && path != key ? key + "=" + value + ": " : "";
    return cause + (path.empty() ? "" : path + ": ") + "expected " + expected + ", got " + got;
}

void applyOverride(SimConfig &config, std::string_view assignment)
{
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw OverrideError(OverrideProblem::NotAnAssignment, "", std::string(assignment), "", "key=value",
                            "\"" + std::string(assignment) + "\"");
    const std::string key(assignment.substr(0, eq));
    const std::string text(assignment.substr(eq + 1));
    const Field *f = findField(key);
    if (!f)
        throw OverrideError(OverrideProblem::UnknownKey, key, text, key, kUnknownKeyExpected, "an unknown key");
    const auto refuse = [&](OverrideProblem problem, const std::string &got) {
        throw OverrideError(problem, key, text, key, expectedOf(*f), got);
    };
    SimConfig updated = config;
    if (f->boolean) {
        if (text != "true" && text != "false")
            refuse(OverrideProblem::WrongType, "\"" + text + "\"");
        *f->boolean(updated) = text == "true";
    } else {
        bool ok = false;
        const double v = QString::fromStdString(text).toDouble(&ok);
        if (!ok)
            refuse(OverrideProblem::WrongType, "\"" + text + "\"");
        if (!rangeOf(*f).contains(v))
            refuse(OverrideProblem::OutOfRange, json::formatNumber(v));
        if (!f->number && v != std::floor(v))
            refuse(OverrideProblem::NotWholeNumber, json::formatNumber(v));
        if (f->number)
            *f->number(updated) = v;
        else if (f->integer)
            *f->integer(updated) = static_cast<int>(v);
        else
            *f->seed(updated) = static_cast<std::uint64_t>(v);
    }
    if (const std::optional<Inconsistency> bad = inconsistencyOf(updated))
        throw OverrideError(OverrideProblem::Inconsistent, key, text, bad->path, bad->expected, bad->got);
    config = updated;
}

QJsonObject profileToJson(const SimProfile &profile)
{
    QJsonObject root;
    root.insert(QStringLiteral("profile"), QString::fromStdString(profile.name));
    if (!profile.description.empty())
        root.insert(QStringLiteral("description"), QString::fromStdString(profile.description));
    SimConfig config = profile.config;
    for (const Field &f : fields()) {
        QJsonValue v;
        if (f.number)
            v = *f.number(config);
        else if (f.integer)
            v = *f.integer(config);
        else if (f.boolean)
            v = *f.boolean(config);
        else
            v = static_cast<double>(*f.seed(config));
        insertAt(root, f.key.key, v);
    }
    return root;
}

} // namespace starbench::hal::sim
