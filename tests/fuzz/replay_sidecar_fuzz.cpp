// Replay sidecars (hal/replay frames.json): the input is the sidecar of a folder that
// also holds two 8 x 8 PGM frames (a.pgm, b.pgm) and a 4 x 4 one (small.pgm), so that
// a sidecar naming them gets as far as the frame checks and playback. The refusals are
// std::invalid_argument (opening) and DeviceFault (playback).
#include "fuzz_support.h"

#include "hal/api/device_fault.h"
#include "hal/replay/replay_manifest.h"
#include "hal/replay/replay_star_sensor.h"

#include <stdexcept>
#include <string>

namespace {

std::string pgm(int width, int height)
{
    std::string file = "P5 " + std::to_string(width) + " " + std::to_string(height) + " 255\n";
    for (int i = 0; i < width * height; ++i)
        file.push_back(static_cast<char>(i * 7));
    return file;
}

void writeFrame(const starbench::fuzz::TempDir &dir, const std::string &name, const std::string &bytes)
{
    dir.write(name, reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace starbench::hal;
    const starbench::fuzz::TempDir dir;
    writeFrame(dir, "a.pgm", pgm(8, 8));
    writeFrame(dir, "b.pgm", pgm(8, 8));
    writeFrame(dir, "small.pgm", pgm(4, 4));
    dir.write("frames.json", data, size);
    try {
        (void)loadReplayManifest(dir.path());
    } catch (const std::invalid_argument &) {
        return 0;
    }
    try {
        const auto sensor = openReplaySensor(dir.path().string(), {.loop = true});
        (void)sensor->info();
        (void)sensor->captureFull();
        (void)sensor->captureWindow({2, 2, 4, 4});
        (void)sensor->captureFull();
        (void)sensor->temperatureC();
    } catch (const DeviceFault &) {
    }
    return 0;
}
