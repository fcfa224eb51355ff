#include "core/run/run_policy_names.h"

#include "core/json/json_reader.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <cmath>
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

constexpr const char *kSource = "run options";

[[noreturn]] void fail(const std::string &field, const std::string &expected, const std::string &got)
{
    throw json::JsonFieldError(kSource, field, expected, got);
}

std::string number(double value, const char *unit = "")
{
    return json::formatNumber(value) + (*unit ? std::string(" ") + unit : "");
}

// Every top-level key, for the message that refuses another one.
std::string knownKeys()
{
    std::string list = "schema, version";
    for (const NumberField &f : kNumbers)
        list += std::string(", ") + f.name;
    for (const IntegerField &f : kIntegers)
        list += std::string(", ") + f.name;
    return list + ", estimator, lab, out_of_range, on_failure, keep_window_images";
}

void positive(double value, const char *field, const char *unit)
{
    if (!std::isfinite(value) || value <= 0.0)
        fail(field, std::string("a number above 0") + (*unit ? std::string(" ") + unit : ""), number(value));
}

} // namespace

void validateRunOptions(const RunOptions &o)
{
    positive(o.settle_threshold_arcsec, "settle_threshold_arcsec", "arcsec");
    positive(o.settle_window_s, "settle_window_s", "s");
    positive(o.settle_poll_hz, "settle_poll_hz", "Hz");
    if (o.settle_poll_hz > 10000.0)
        fail("settle_poll_hz", "a number at most 10000 Hz", number(o.settle_poll_hz, "Hz"));
    if (o.settle_window_s * o.settle_poll_hz < 1.0)
        fail("settle_window_s", "a window spanning at least one poll period (1 / settle_poll_hz = "
                                    + number(1.0 / o.settle_poll_hz, "s") + ")", number(o.settle_window_s, "s"));
    positive(o.settle_timeout_s, "settle_timeout_s", "s");
    if (o.settle_timeout_s < o.settle_window_s)
        fail("settle_timeout_s", "a number at least settle_window_s (" + number(o.settle_window_s, "s") + ")",
             number(o.settle_timeout_s, "s"));
    positive(o.move_timeout_s, "move_timeout_s", "s");
    positive(o.position_tolerance_arcsec, "position_tolerance_arcsec", "arcsec");
    if (o.window_px < 5)
        fail("window_px", "a whole number at least 5 px", number(o.window_px, "px"));
    if (o.acquisition_window_px < o.window_px || o.acquisition_window_px > kMaxAcquisitionWindowPx)
        fail("acquisition_window_px", "a whole number from window_px (" + number(o.window_px, "px") + ") to "
                                          + number(kMaxAcquisitionWindowPx, "px"),
             number(o.acquisition_window_px, "px"));
    if (!std::isfinite(o.min_snr) || o.min_snr < 0.0)
        fail("min_snr", "a number at least 0", number(o.min_snr));
    if (!kCentroidEstimatorNames.findName(o.estimator))
        fail("estimator", kCentroidEstimatorNames.expected(), "value " + std::to_string(static_cast<int>(o.estimator)));
    const LabLimits &lab = o.lab;
    for (const LabField &f : kLab)
        if (!std::isfinite(lab.*f.member))
            fail(std::string("lab.") + f.name, "a finite number", number(lab.*f.member));
    if (lab.temperature_min_c >= lab.temperature_max_c)
        fail("lab.temperature_min_c", "a number below lab.temperature_max_c (" + number(lab.temperature_max_c, "degC") + ")",
             number(lab.temperature_min_c, "degC"));
    if (lab.humidity_min_pct < 0.0 || lab.humidity_max_pct > 100.0 || lab.humidity_min_pct >= lab.humidity_max_pct)
        fail("lab.humidity_min_pct", "0 <= lab.humidity_min_pct < lab.humidity_max_pct <= 100 %",
             number(lab.humidity_min_pct, "%") + " and " + number(lab.humidity_max_pct, "%"));
    if (!kOutOfRangePolicyNames.findName(o.out_of_range))
        fail("out_of_range", kOutOfRangePolicyNames.expected(), "value " + std::to_string(static_cast<int>(o.out_of_range)));
    positive(o.environment_period_s, "environment_period_s", "s");
    if (o.max_retries < 0 || o.max_retries > 100)
        fail("max_retries", "a whole number in 0 .. 100", number(o.max_retries));
    if (!kStepFailurePolicyNames.findName(o.on_failure))
        fail("on_failure", kStepFailurePolicyNames.expected(), "value " + std::to_string(static_cast<int>(o.on_failure)));
    if (!std::isfinite(o.retry_backoff_s) || o.retry_backoff_s < 0.0 || o.retry_backoff_s > 3600.0)
        fail("retry_backoff_s", "a number in 0 .. 3600 s", number(o.retry_backoff_s, "s"));
    if (!std::isfinite(o.retry_backoff_max_s) || o.retry_backoff_max_s < o.retry_backoff_s
        || o.retry_backoff_max_s > 3600.0)
        fail("retry_backoff_max_s", "a number from retry_backoff_s (" + number(o.retry_backoff_s, "s") + ") to 3600 s",
             number(o.retry_backoff_max_s, "s"));
    if (o.max_consecutive_failed_steps < 0)
        fail("max_consecutive_failed_steps", "a whole number at least 0 (0: never)", number(o.max_consecutive_failed_steps));
    positive(o.frozen_after_s, "frozen_after_s", "s");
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
    json::JsonObjectReader root = json::parseJsonObject(json, kSource);
    if (const std::optional<std::string> schema = root.optionalString("schema"); schema && *schema != kSchema)
        root.fail("schema", std::string("\"") + kSchema + "\"", "\"" + *schema + "\"");
    if (const std::optional<int> version = root.optionalInteger("version"); version && *version != kVersion)
        root.fail("version", std::to_string(kVersion), std::to_string(*version));

    RunOptions options;  // a missing field keeps its default
    for (const NumberField &f : kNumbers)
        if (const std::optional<double> value = root.optionalNumber(f.name))
            options.*f.member = *value;
    for (const IntegerField &f : kIntegers)
        if (const std::optional<int> value = root.optionalInteger(f.name))
            options.*f.member = *value;
    options.estimator = root.optionalChoice("estimator", kCentroidEstimatorNames).value_or(options.estimator);
    options.out_of_range = root.optionalChoice("out_of_range", kOutOfRangePolicyNames).value_or(options.out_of_range);
    options.on_failure = root.optionalChoice("on_failure", kStepFailurePolicyNames).value_or(options.on_failure);
    options.keep_window_images = root.optionalBoolean("keep_window_images").value_or(options.keep_window_images);
    if (std::optional<json::JsonObjectReader> lab = root.optionalObject("lab")) {
        for (const LabField &f : kLab)
            if (const std::optional<double> value = lab->optionalNumber(f.name))
                options.lab.*f.member = *value;
        lab->refuseUnread("one of temperature_min_c, temperature_max_c, humidity_min_pct, humidity_max_pct");
    }
    root.refuseUnread("one of " + knownKeys());
    validateRunOptions(options);
    return options;
}

} // namespace starbench
