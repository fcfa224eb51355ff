#pragma once

#include "core/imageio/image16.h"
#include "hal/api/star_sensor.h"
#include "hal/replay/replay_manifest.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace starbench::hal {

struct ReplayOptions {
    // Start again at the first frame when the last one has been played; the timestamps
    // of each new pass continue after the previous pass (docs/REPLAY.md).
    bool loop = false;
};

// A star sensor that plays back frames recorded earlier (a directory of FITS / PNG /
// TIFF / PGM files or one FITS cube, described by its frames.json sidecar), so data
// captured by a lab's own tools can be analysed like a live sensor's. Each capture
// takes the next recorded frame; captureWindow cuts the requested window out of it.
// The recorded exposure and gain are the only ones it accepts, and it has no attitude
// stream. Thread-safe: every method locks one mutex.
class ReplayStarSensor : public StarSensor {
public:
    ReplayStarSensor(ReplayManifest manifest, ReplayOptions options);

    SensorInfo info() const override;
    void setExposure(double exposure_ms) override;  // DeviceFault unless the recorded value
    double exposureMs() const override;
    void setGain(double gain_e_per_adu) override;   // DeviceFault unless the recorded value
    double gainEPerAdu() const override;
    Frame captureFull() override;
    Frame captureWindow(const PixelWindow &window) override;
    double temperatureC() const override;

    // Recorded frames carry no attitude output: these throw DeviceFault (the rate reads 0).
    void setAttitudeRate(double rate_hz) override;
    double attitudeRateHz() const override;
    AttitudeSample nextAttitude() override;

    std::size_t frameCount() const;     // recorded frames, one pass
    std::size_t framesPlayed() const;   // captures so far, every pass

private:
    const Image16 &nextImage(double &timestamp_s);  // caller holds mutex_

    const ReplayManifest manifest_;
    const ReplayOptions options_;
    const double loop_period_s_;  // timestamp offset from one pass to the next
    mutable std::mutex mutex_;
    std::size_t played_ = 0;
    std::filesystem::path cached_file_;  // the last file read, so a cube is read once
    std::vector<Image16> cached_frames_;
};

// Opens <directory>/frames.json and checks every frame it names. Throws
// std::invalid_argument naming the sidecar field or the frame that is wrong.
std::unique_ptr<ReplayStarSensor> openReplaySensor(const std::string &directory, const ReplayOptions &options = {});

} // namespace starbench::hal
