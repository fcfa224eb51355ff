#include "hal/replay/replay_manifest.h"

#include "core/json/json_error.h"
#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "hal/replay/replay_json.h"

#include <algorithm>
#include <stdexcept>

namespace starbench::hal {
namespace {

using replay_detail::Sidecar;

// The frame count and size of each file, reading a file once however often it is listed
// in a row (the frames of a cube).
class FrameShapes {
public:
    // Throws std::invalid_argument "<sidecar>: <what> (<file>): <reader's message>".
    const std::vector<Image16> &frames(const std::filesystem::path &sidecar, const std::string &what,
                                       const std::filesystem::path &file)
    {
        if (file != file_) {
            try {
                frames_ = readImageFrames(file);
            } catch (const ImageFileError &e) {
                throw std::invalid_argument(sidecar.string() + ": " + what + " (" + file.filename().string()
                                            + "): " + e.what());
            }
            file_ = file;
        }
        return frames_;
    }

private:
    std::filesystem::path file_;
    std::vector<Image16> frames_;
};

void checkSize(const ReplayManifest &manifest, const std::string &what, const ReplayFrameEntry &entry,
               const Image16 &image)
{
    if (image.width == manifest.sensor.width_px && image.height == manifest.sensor.height_px)
        return;
    throw std::invalid_argument(manifest.sidecar.string() + ": " + what + " (" + entry.file.filename().string()
                                + ", frame " + std::to_string(entry.frame_in_file) + ") is "
                                + std::to_string(image.width) + " x " + std::to_string(image.height)
                                + " px; the sensor is " + std::to_string(manifest.sensor.width_px) + " x "
                                + std::to_string(manifest.sensor.height_px) + " px");
}

void addListedFrames(ReplayManifest &manifest, const Sidecar &sidecar, const std::filesystem::path &directory)
{
    FrameShapes shapes;
    for (std::size_t i = 0; i < sidecar.frames.size(); ++i) {
        const auto &listed = sidecar.frames[i];
        const std::string what = "frames[" + std::to_string(i) + "]";
        ReplayFrameEntry entry{directory / listed.file, listed.hdu.value_or(0), listed.timestamp_s};
        const std::vector<Image16> &frames = shapes.frames(manifest.sidecar, what, entry.file);
        const int count = static_cast<int>(frames.size());
        if (!listed.hdu && count > 1)
            throw json::JsonFieldError(manifest.sidecar.string(), what + ".hdu",
                                       "the frame's index (" + listed.file + " holds " + std::to_string(count)
                                           + " frames)",
                                       "nothing");
        if (entry.frame_in_file >= count)
            throw json::JsonFieldError(manifest.sidecar.string(), what + ".hdu",
                                       "a whole number in 0 .. " + std::to_string(count - 1) + " (the frames of "
                                           + listed.file + ")",
                                       std::to_string(entry.frame_in_file));
        checkSize(manifest, what, entry, frames[std::size_t(entry.frame_in_file)]);
        manifest.frames.push_back(std::move(entry));
    }
}

// Every frame of every matching file, files in name order, frames in file order.
void addPatternFrames(ReplayManifest &manifest, const Sidecar &sidecar, const std::filesystem::path &directory)
{
    std::vector<std::filesystem::path> files;
    for (const auto &item : std::filesystem::directory_iterator(directory)) {
        const std::string name = item.path().filename().string();
        if (item.is_regular_file() && name != manifest.sidecar.filename().string()
            && matchesFilePattern(name, sidecar.pattern))
            files.push_back(item.path());
    }
    if (files.empty())
        throw json::JsonFieldError(manifest.sidecar.string(), "pattern", "a pattern matching a file in " + directory.string(),
                                   "\"" + sidecar.pattern + "\", which matches none");
    std::sort(files.begin(), files.end());
    FrameShapes shapes;
    for (const auto &file : files) {
        const std::string what = "pattern file";
        const std::vector<Image16> &frames = shapes.frames(manifest.sidecar, what, file);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            ReplayFrameEntry entry{file, static_cast<int>(k),
                                   static_cast<double>(manifest.frames.size()) * sidecar.frame_interval_s};
            checkSize(manifest, what, entry, frames[k]);
            manifest.frames.push_back(std::move(entry));
        }
    }
}

} // namespace

bool matchesFilePattern(const std::string &name, const std::string &pattern)
{
    // Iterative glob: on a mismatch, let the last '*' swallow one more character.
    std::size_t n = 0, p = 0, star = std::string::npos, resume = 0;
    while (n < name.size()) {
        if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
            ++n;
            ++p;
        } else if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            resume = n;
        } else if (star != std::string::npos) {
            p = star + 1;
            n = ++resume;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*')
        ++p;
    return p == pattern.size();
}

ReplayManifest loadReplayManifest(const std::filesystem::path &directory)
{
    if (!std::filesystem::is_directory(directory))
        throw std::invalid_argument(directory.string() + ": the replay directory does not exist");
    ReplayManifest manifest;
    manifest.sidecar = directory / "frames.json";
    const Sidecar sidecar = replay_detail::parseSidecar(manifest.sidecar);
    manifest.sensor = sidecar.sensor;
    manifest.exposure_ms = sidecar.exposure_ms;
    manifest.gain_e_per_adu = sidecar.gain_e_per_adu;
    manifest.temperature_c = sidecar.temperature_c;
    if (sidecar.pattern.empty())
        addListedFrames(manifest, sidecar, directory);
    else
        addPatternFrames(manifest, sidecar, directory);
    return manifest;
}

} // namespace starbench::hal
