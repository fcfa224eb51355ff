#pragma once

#include "hal/replay/replay_manifest.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal::replay_detail {

// A frame as the sidecar lists it, before its file is opened.
struct SidecarFrame {
    std::string file;
    std::optional<int> hdu;  // frame within a multi-frame file
    double timestamp_s = 0.0;
};

// The sidecar's content: either an explicit frame list or a file pattern with an interval.
struct Sidecar {
    SensorInfo sensor;
    double exposure_ms = 0.0;
    double gain_e_per_adu = 0.0;
    double temperature_c = 0.0;
    std::vector<SidecarFrame> frames;  // empty when pattern is set
    std::string pattern;
    double frame_interval_s = 0.0;
};

// Parses and range-checks frames.json; throws json::JsonFieldError (core/json)
// "<sidecar>: <key.path>: expected ..., got ...".
Sidecar parseSidecar(const std::filesystem::path &sidecar);

} // namespace starbench::hal::replay_detail
