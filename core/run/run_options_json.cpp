#include "core/run/runner.h"

#include "hal/files/json_duplicate_keys.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <QString>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr const char *kSchema = "starbench.run-options";
constexpr int kVersion = 1;

struct NumberField {
    const char *name;
    double RunOptions::*member;
};
constexpr NumberField kNumbers[] = {
    {"settle_threshold_arcsec", &RunOptions::settle_threshold_arcsec},
    {"settle_window_s", &RunOptions::settle_window_s},
    {"settle_poll_hz", &RunOptions::settle_poll_hz},
    {"settle_timeout_s", &RunOptions::settle_timeout_s},
    {"move_timeout_s", &RunOptions::move_timeout_s},
    {"position_tolerance_arcsec", &RunOptions::position_tolerance_arcsec},
    {"min_snr", &RunOptions::min_snr},
    {"environment_period_s", &RunOptions::environment_period_s},
    {"retry_backoff_s", &RunOptions::retry_backoff_s},
    {"retry_backoff_max_s", &RunOptions::retry_backoff_max_s},
    {"frozen_after_s", &RunOptions::frozen_after_s},
};

struct IntegerField {
    const char *name;
    int RunOptions::*member;
};
constexpr IntegerField kIntegers[] = {
    {"window_px", &RunOptions::window_px},
    {"acquisition_window_px", &RunOptions::acquisition_window_px},
    {"max_retries", &RunOptions::max_retries},
    {"max_consecutive_failed_steps", &RunOptions::max_consecutive_failed_steps},
};

struct LabField {
    const char *name;
    double LabLimits::*member;
};
constexpr LabField kLab[] = {
    {"temperature_min_c", &LabLimits::temperature_min_c},
    {"temperature_max_c", &LabLimits::temperature_max_c},
    {"humidity_min_pct", &LabLimits::humidity_min_pct},
    {"humidity_max_pct", &LabLimits::humidity_max_pct},
};

[[noreturn]] void fail(const std::string &field, const std::string &problem)
{
    throw std::invalid_argument("run option " + field + " " + problem);
}

std::string describe(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null:
        return "null";
    case QJsonValue::Bool:
        return "a boolean";
    case QJsonValue::Double:
        return "a number";
    case QJsonValue::String:
        return "a string";
    case QJsonValue::Array:
        return "an array";
    case QJsonValue::Object:
        return "an object";
    case QJsonValue::Undefined:
        break;
    }
    return "undefined";
}

double numberOf(const QJsonValue &value, const std::string &field)
{
    if (!value.isDouble())
        fail(field, "must be a number, got " + describe(value));
    return value.toDouble();
}

int integerOf(const QJsonValue &value, const std::string &field)
{
    const double number = numberOf(value, field);
    if (std::floor(number) != number || number < std::numeric_limits<int>::min()
        || number > std::numeric_limits<int>::max())
        fail(field, "must be an integer, got " + std::to_string(number));
    return static_cast<int>(number);
}

std::string stringOf(const QJsonValue &value, const std::string &field)
{
    if (!value.isString())
        fail(field, "must be a string, got " + describe(value));
    return value.toString().toStdString();
}

void positive(double value, const char *field)
{
    if (!std::isfinite(value) || value <= 0.0)
        fail(field, "must be a positive number, got " + std::to_string(value));
}

} // namespace

void validateRunOptions(const RunOptions &o)
{
    positive(o.settle_threshold_arcsec, "settle_threshold_arcsec");
    positive(o.settle_window_s, "settle_window_s");
    positive(o.settle_poll_hz, "settle_poll_hz");
    if (o.settle_poll_hz > 10000.0)
        fail("settle_poll_hz", "must be at most 10000 Hz, got " + std::to_string(o.settle_poll_hz));
    if (o.settle_window_s * o.settle_poll_hz < 1.0)
        fail("settle_window_s", "must span at least one poll period (1 / settle_poll_hz = "
                                    + std::to_string(1.0 / o.settle_poll_hz) + " s), got "
                                    + std::to_string(o.settle_window_s) + " s");
    positive(o.settle_timeout_s, "settle_timeout_s");
    if (o.settle_timeout_s < o.settle_window_s)
        fail("settle_timeout_s", "must be at least settle_window_s (" + std::to_string(o.settle_window_s)
                                     + " s), got " + std::to_string(o.settle_timeout_s) + " s");
    positive(o.move_timeout_s, "move_timeout_s");
    positive(o.position_tolerance_arcsec, "position_tolerance_arcsec");
    if (o.window_px < 5)
        fail("window_px", "must be at least 5 px, got " + std::to_string(o.window_px));
    if (o.acquisition_window_px < o.window_px || o.acquisition_window_px > kMaxAcquisitionWindowPx)
        fail("acquisition_window_px", "must be between window_px (" + std::to_string(o.window_px) + ") and "
                                          + std::to_string(kMaxAcquisitionWindowPx) + " px, got "
                                          + std::to_string(o.acquisition_window_px));
    if (!std::isfinite(o.min_snr) || o.min_snr < 0.0)
        fail("min_snr", "must be a number >= 0, got " + std::to_string(o.min_snr));
    try {
        static_cast<void>(estimatorName(o.estimator));  // throws for a value outside the enum
    } catch (const std::invalid_argument &) {
        fail("estimator", "must be cog, cog2, iwc or gauss, got value " + std::to_string(static_cast<int>(o.estimator)));
    }
    const LabLimits &lab = o.lab;
    for (const LabField &f : kLab)
        if (!std::isfinite(lab.*f.member))
            fail(std::string("lab.") + f.name, "must be a finite number");
    if (lab.temperature_min_c >= lab.temperature_max_c)
        fail("lab.temperature_min_c", "must be below lab.temperature_max_c (" + std::to_string(lab.temperature_max_c)
                                          + " degC), got " + std::to_string(lab.temperature_min_c) + " degC");
    if (lab.humidity_min_pct < 0.0 || lab.humidity_max_pct > 100.0 || lab.humidity_min_pct >= lab.humidity_max_pct)
        fail("lab.humidity_min_pct", "and lab.humidity_max_pct must satisfy 0 <= min < max <= 100 %, got "
                                         + std::to_string(lab.humidity_min_pct) + " and "
                                         + std::to_string(lab.humidity_max_pct));
    if (o.out_of_range != OutOfRangePolicy::Warn && o.out_of_range != OutOfRangePolicy::Pause)
        fail("out_of_range", "must be warn or pause");
    positive(o.environment_period_s, "environment_period_s");
    if (o.max_retries < 0 || o.max_retries > 100)
        fail("max_retries", "must be between 0 and 100, got " + std::to_string(o.max_retries));
    if (o.on_failure != StepFailurePolicy::Skip && o.on_failure != StepFailurePolicy::Pause
        && o.on_failure != StepFailurePolicy::Abort)
        fail("on_failure", "must be skip, pause or abort");
    if (!std::isfinite(o.retry_backoff_s) || o.retry_backoff_s < 0.0 || o.retry_backoff_s > 3600.0)
        fail("retry_backoff_s", "must be between 0 and 3600 s, got " + std::to_string(o.retry_backoff_s));
    if (!std::isfinite(o.retry_backoff_max_s) || o.retry_backoff_max_s < o.retry_backoff_s
        || o.retry_backoff_max_s > 3600.0)
        fail("retry_backoff_max_s", "must be between retry_backoff_s and 3600 s, got "
                                        + std::to_string(o.retry_backoff_max_s));
    if (o.max_consecutive_failed_steps < 0)
        fail("max_consecutive_failed_steps", "must be 0 (never) or more, got "
                                                 + std::to_string(o.max_consecutive_failed_steps));
    positive(o.frozen_after_s, "frozen_after_s");
}

std::string runOptionsToJson(const RunOptions &options)
{
    QJsonObject root;
    root.insert("schema", kSchema);
    root.insert("version", kVersion);
    for (const NumberField &f : kNumbers)
        root.insert(f.name, options.*f.member);
    for (const IntegerField &f : kIntegers)
        root.insert(f.name, options.*f.member);
    root.insert("estimator", QString::fromStdString(std::string(estimatorName(options.estimator))));
    QJsonObject lab;
    for (const LabField &f : kLab)
        lab.insert(f.name, options.lab.*f.member);
    root.insert("lab", lab);
    root.insert("out_of_range", QString::fromStdString(outOfRangePolicyName(options.out_of_range)));
    root.insert("on_failure", QString::fromStdString(stepFailurePolicyName(options.on_failure)));
    root.insert("keep_window_images", options.keep_window_images);
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

RunOptions runOptionsFromJson(const std::string &json)
{
    QJsonParseError error;
    const QJsonDocument document =
        QJsonDocument::fromJson(QByteArray(json.data(), static_cast<qsizetype>(json.size())), &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument("run options are not valid JSON (at offset " + std::to_string(error.offset)
                                    + "): " + error.errorString().toStdString());
    if (!document.isObject())
        throw std::invalid_argument("run options must be a JSON object");
    files::rejectDuplicateJsonKeys(json, "run options");
    const QJsonObject root = document.object();

    RunOptions options;
    for (auto it = root.begin(); it != root.end(); ++it) {
        const std::string key = it.key().toStdString();
        const QJsonValue value = it.value();
        bool known = false;
        for (const NumberField &f : kNumbers)
            if (key == f.name) {
                options.*f.member = numberOf(value, key);
                known = true;
            }
        for (const IntegerField &f : kIntegers)
            if (key == f.name) {
                options.*f.member = integerOf(value, key);
                known = true;
            }
        if (known)
            continue;
        if (key == "schema") {
            if (stringOf(value, key) != kSchema)
                fail(key, std::string("must be \"") + kSchema + "\", got \"" + value.toString().toStdString() + "\"");
        } else if (key == "version") {
            if (integerOf(value, key) != kVersion)
                fail(key, "must be " + std::to_string(kVersion) + ", got " + std::to_string(integerOf(value, key)));
        } else if (key == "estimator") {
            try {
                options.estimator = parseEstimator(stringOf(value, key));
            } catch (const std::invalid_argument &e) {
                fail(key, std::string("is not an estimator: ") + e.what());
            }
        } else if (key == "out_of_range") {
            const std::string name = stringOf(value, key);
            if (name == "warn")
                options.out_of_range = OutOfRangePolicy::Warn;
            else if (name == "pause")
                options.out_of_range = OutOfRangePolicy::Pause;
            else
                fail(key, "must be \"warn\" or \"pause\", got \"" + name + "\"");
        } else if (key == "on_failure") {
            const std::string name = stringOf(value, key);
            if (name == "skip")
                options.on_failure = StepFailurePolicy::Skip;
            else if (name == "pause")
                options.on_failure = StepFailurePolicy::Pause;
            else if (name == "abort")
                options.on_failure = StepFailurePolicy::Abort;
            else
                fail(key, "must be \"skip\", \"pause\" or \"abort\", got \"" + name + "\"");
        } else if (key == "keep_window_images") {
            if (!value.isBool())
                fail(key, "must be a boolean, got " + describe(value));
            options.keep_window_images = value.toBool();
        } else if (key == "lab") {
            if (!value.isObject())
                fail(key, "must be an object, got " + describe(value));
            const QJsonObject lab = value.toObject();
            for (auto l = lab.begin(); l != lab.end(); ++l) {
                const std::string lab_key = "lab." + l.key().toStdString();
                bool lab_known = false;
                for (const LabField &f : kLab)
                    if (l.key() == QLatin1String(f.name)) {
                        options.lab.*f.member = numberOf(l.value(), lab_key);
                        lab_known = true;
                    }
                if (!lab_known)
                    throw std::invalid_argument("unknown run option " + lab_key);
            }
        } else {
            throw std::invalid_argument("unknown run option " + key);
        }
    }
    validateRunOptions(options);
    return options;
}

} // namespace starbench
