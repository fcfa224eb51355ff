#include "hal/sim/sim_profile.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace starbench::hal::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
        {{"seed", "integer", 0, 9007199254740992.0}, {}, {}, {}, [](SimConfig &c) { return &c.seed; }},
    };
    return all;
}

// A key or value a profile or an override cannot take: what() places it (`where: detail`),
// applyOverride turns it into an OverrideError.
class SettingError : public std::invalid_argument {
public:
    SettingError(OverrideProblem what_is_wrong, const std::string &where, const std::string &what_without_where)
        : std::invalid_argument(where + ": " + what_without_where), problem(what_is_wrong), detail(what_without_where)
    {
    }
    OverrideProblem problem;
    std::string detail;
};

const Field *findField(const std::string &key)
{
    for (const Field &f : fields())
        if (f.key.key == key)
            return &f;
    return nullptr;
}

std::string numberText(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

// Sets one field from a JSON value, checking its type and range.
void setField(SimConfig &config, const Field &f, const QJsonValue &value, const std::string &where)
{
    const std::string &key = f.key.key;
    if (f.boolean) {
        if (!value.isBool())
            throw SettingError(OverrideProblem::WrongType, where, key + " must be true or false");
        *f.boolean(config) = value.toBool();
        return;
    }
    if (!value.isDouble())
        throw SettingError(OverrideProblem::WrongType, where, key + " must be a number");
    const double v = value.toDouble();
    if (!std::isfinite(v) || v < f.key.min_value || v > f.key.max_value)
        throw SettingError(OverrideProblem::OutOfRange, where,
                           key + " = " + numberText(v) + " is outside " + numberText(f.key.min_value) + " .. "
                               + numberText(f.key.max_value));
    if ((f.integer || f.seed) && v != std::floor(v))
        throw SettingError(OverrideProblem::NotWholeNumber, where, key + " must be a whole number, got " + numberText(v));
    if (f.number)
        *f.number(config) = v;
    else if (f.integer)
        *f.integer(config) = static_cast<int>(v);
    else
        *f.seed(config) = static_cast<std::uint64_t>(v);
}

void setFromObject(SimConfig &config, const QJsonObject &object, const std::string &prefix, const std::string &where)
{
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string key = prefix + it.key().toStdString();
        if (prefix.empty() && (key == "profile" || key == "description"))
            continue;
        if (it.value().isObject()) {
            setFromObject(config, it.value().toObject(), key + ".", where);
            continue;
        }
        const Field *f = findField(key);
        if (!f)
            throw SettingError(OverrideProblem::UnknownKey, where,
                               "unknown parameter " + key + " (`starbench profile show default` lists them all)");
        setField(config, *f, it.value(), where);
    }
}

// Each pair of limits must have min < max; the message names both keys.
void checkLimits(const TurntableLimits &l, const std::string &prefix, const std::string &where)
{
    auto check = [&](const char *axis, double min_deg, double max_deg) {
        if (min_deg < max_deg)
            return;
        throw SettingError(OverrideProblem::Inconsistent, where,
                           prefix + axis + "_min_deg = " + numberText(min_deg) + " is not below " + prefix + axis
                               + "_max_deg = " + numberText(max_deg) + " (limits must have min < max)");
    };
    check("rotation", l.rotation_min_deg, l.rotation_max_deg);
    check("tilt", l.tilt_min_deg, l.tilt_max_deg);
}

void checkConsistency(const SimConfig &c, const std::string &where)
{
    checkLimits(c.turntable.limits, "turntable.limits.", where);
    checkLimits(c.turntable.hard_limits, "turntable.hard_limits.", where);
    if (c.detector.bias_adu >= std::exp2(c.detector.adc_bits) - 1.0)
        throw SettingError(OverrideProblem::Inconsistent, where, "detector.bias_adu must be below the ADC range");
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
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument("profile " + source + ": not valid JSON at offset "
                                    + std::to_string(error.offset) + ": " + error.errorString().toStdString());
    if (!doc.isObject())
        throw std::invalid_argument("profile " + source + ": the top level must be a JSON object");
    files::rejectDuplicateJsonKeys(std::string_view(json.constData(), std::size_t(json.size())), "profile " + source);
    const QJsonObject root = doc.object();
    SimProfile profile;
    profile.name = root.value(QStringLiteral("profile")).toString(QString::fromStdString(source)).toStdString();
    profile.description = root.value(QStringLiteral("description")).toString().toStdString();
    const std::string where = "profile " + source;
    setFromObject(profile.config, root, "", where);
    checkConsistency(profile.config, where);
    return profile;
}

SimProfile readProfileFile(const std::string &path)
{
    std::string json;
    try {
        json = files::readBoundedFile(path, "profile file");
    } catch (const files::FileReadError &e) {
        throw std::invalid_argument(e.what());
    }
    return parseProfile(QByteArray::fromStdString(json), path);
}

OverrideError::OverrideError(OverrideProblem problem, std::string key, std::string value, const std::string &detail)
    : std::invalid_argument("--set: " + detail), problem_(problem), key_(std::move(key)), value_(std::move(value)),
      detail_(detail)
{
}

void applyOverride(SimConfig &config, std::string_view assignment)
{
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw OverrideError(OverrideProblem::NotAnAssignment, "", std::string(assignment),
                            "expects key=value, got \"" + std::string(assignment) + "\"");
    const std::string key(assignment.substr(0, eq));
    const std::string text(assignment.substr(eq + 1));
    const Field *f = findField(key);
    if (!f)
        throw OverrideError(OverrideProblem::UnknownKey, key, text,
                            "unknown parameter " + key + " (`starbench profile show default` lists them all)");
    QJsonValue value;
    if (f->boolean) {
        if (text != "true" && text != "false")
            throw OverrideError(OverrideProblem::WrongType, key, text,
                                key + " must be true or false, got \"" + text + "\"");
        value = text == "true";
    } else {
        bool ok = false;
        const double v = QString::fromStdString(text).toDouble(&ok);
        if (!ok)
            throw OverrideError(OverrideProblem::WrongType, key, text, key + " must be a number, got \"" + text + "\"");
        value = v;
    }
    SimConfig updated = config;
    try {
        setField(updated, *f, value, "--set");
        checkConsistency(updated, "--set " + key);
    } catch (const SettingError &e) {
        // An inconsistency may name other keys only: say which override caused it.
        throw OverrideError(e.problem, key, text,
                            e.problem == OverrideProblem::Inconsistent ? key + "=" + text + ": " + e.detail : e.detail);
    }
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
