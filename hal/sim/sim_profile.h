#pragma once

#include "hal/sim/sim_config.h"

#include <QByteArray>
#include <QJsonObject>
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

// Parses a profile. Throws std::invalid_argument naming `source` and the key for
// malformed JSON, a key given twice in one object, unknown keys, wrong types and values
// out of range.
SimProfile parseProfile(const QByteArray &json, const std::string &source);
// A profile file (at most files::kMaxConfigFileBytes, a regular file: never a device or
// FIFO), parsed as parseProfile does; throws std::invalid_argument naming the file.
SimProfile readProfileFile(const std::string &path);

// Applies "dotted.key=value" to a configuration, with the same checks.
void applyOverride(SimConfig &config, std::string_view assignment);

// The effective profile: every key with its value.
QJsonObject profileToJson(const SimProfile &profile);

} // namespace starbench::hal::sim
