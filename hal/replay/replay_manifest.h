#pragma once

#include "hal/api/star_sensor.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal {

// One recorded frame: a file of the directory and, for a multi-frame file (FITS cube,
// multi-page TIFF), which of its frames (0-based).
struct ReplayFrameEntry {
    std::filesystem::path file;
    int frame_in_file = 0;
    double timestamp_s = 0.0;
};

// The capture metadata of a replay directory, from its sidecar frames.json
// (docs/REPLAY.md). Frames listed by "pattern" are already expanded to single entries.
struct ReplayManifest {
    std::filesystem::path sidecar;  // the frames.json the manifest came from
    SensorInfo sensor;
    double exposure_ms = 0.0;
    double gain_e_per_adu = 0.0;
    double temperature_c = 0.0;
    std::vector<ReplayFrameEntry> frames;
};

// Reads <directory>/frames.json and checks every frame against it: each file exists,
// holds the frame asked for, and has the sensor's size. Throws std::invalid_argument
// whose message names the sidecar and the field (or the frame) that is wrong.
ReplayManifest loadReplayManifest(const std::filesystem::path &directory);

// True when the file name matches a glob of '*' (any run) and '?' (one character).
bool matchesFilePattern(const std::string &name, const std::string &pattern);

} // namespace starbench::hal
