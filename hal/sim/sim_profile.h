#pragma once

#include "hal/sim/sim_config.h"

#include <QByteArray>
#include <QJsonObject>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace starbench::hal::sim {

// A named set of simulator parameters. In JSON every parameter sits at its dotted key
// (`detector.read_noise_e`), nested as objects; the unit is in the key's name. Keys
// a profile leaves out keep the defaults of sim_config.h.
struct SimProfile {
    std::string name;
    std::string description;
    SimConfig config;
};

// One parameter a profile can set: its dotted key and its allowed range.
struct ProfileKey {
    std::string key;
    std::string kind;  // "number", "integer" or "boolean"
    double min_value;
    double max_value;
};
const std::vector<ProfileKey> &profileKeys();

// Parses a profile with core/json's reader. Throws json::JsonFieldError of the one shape
// ("lab.json: detector.gain_e_per_adu: expected a number in 0.01 .. 1000, got -1") for
// malformed JSON, a key given twice in one object, unknown keys, wrong types, values out
// of range and limits with min >= max.
SimProfile parseProfile(const QByteArray &json, const std::string &source);
// A profile file (at most files::kMaxConfigFileBytes, a regular file: never a device or
// FIFO), parsed as parseProfile does; throws std::invalid_argument naming the file.
SimProfile readProfileFile(const std::string &path);

// What is wrong with one "key=value" override.
enum class OverrideProblem {
    NotAnAssignment,  // no '=' or no key before it
    UnknownKey,       // the key is not a profile key
    WrongType,        // not a number, or not true/false for a boolean key
    OutOfRange,       // a number outside the key's range
    NotWholeNumber,   // a fraction for an integer key
    Inconsistent,     // valid alone, but it leaves the profile inconsistent (limits min >= max ...)
};

// A refused override. what() is "--set: " + detail(); detail() names the key and the value
// without saying where the override came from, so a caller can place it (a bench file's
// sim.set[i]): "PATH: expected EXPECTED, got GOT", PATH the key (for an inconsistency the
// key it leaves wrong, after "key=value: " when that is another key).
class OverrideError : public std::invalid_argument {
public:
    OverrideError(OverrideProblem problem, std::string key, std::string value, std::string path, std::string expected,
                  std::string got);
    OverrideProblem problem() const { return problem_; }
    const std::string &key() const { return key_; }      // empty for NotAnAssignment
    const std::string &value() const { return value_; }  // the text after '=' (the whole assignment for NotAnAssignment)
    const std::string &path() const { return path_; }    // the key the problem is in; empty for NotAnAssignment
    const std::string &expected() const { return expected_; }
    const std::string &got() const { return got_; }
    const std::string &detail() const { return detail_; }

private:
    static std::string detailOf(OverrideProblem problem, const std::string &key, const std::string &value,
                                const std::string &path, const std::string &expected, const std::string &got);

    OverrideProblem problem_;
    std::string key_;
    std::string value_;
    std::string path_;
    std::string expected_;
    std::string got_;
    std::string detail_;
};

// Applies "dotted.key=value" to a configuration, with the same checks as a profile file.
// Throws OverrideError; a refused override leaves the configuration unchanged.
void applyOverride(SimConfig &config, std::string_view assignment);

// The effective profile: every key with its value.
QJsonObject profileToJson(const SimProfile &profile);

} // namespace starbench::hal::sim
