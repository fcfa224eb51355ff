// The GenICam stream's benchmark: Aravis's stock fake camera (arv-fake-gv-camera-0.8, a
// process of its own on 127.0.0.1) streams 2048 x 2048 Mono16 for a while, and every frame
// the stream completes is taken and searched for stars over the whole frame (detectSpots,
// the acquisition's search). Prints the stream's counters (complete, incomplete,
// underruns, missing frames and packets) and whether the search kept up: no frame
// replaced by a newer one before it was taken.
//
//   build/<preset>/bin/genicam_bench [--seconds 60] [--rate HZ] [--size 2048]
#include "core/spots/detection.h"
#include "core/spots/image_view.h"
#include "genicam_fake.h"
#include "hal/camera/genicam_device.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

using namespace starbench;

namespace {

struct Options {
    double seconds = 60.0;
    double rate_hz = 0.0;  // 0: the fake's top rate for the size (its AcquisitionFrameRate maximum)
    int size_px = 2048;
};

Options parse(int argc, char **argv)
{
    Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        const double value = std::atof(argv[i + 1]);
        if (key == "--seconds" && value > 0)
            o.seconds = value;
        else if (key == "--rate" && value >= 0)
            o.rate_hz = value;
        else if (key == "--size" && value >= 16)
            o.size_px = static_cast<int>(value);
        else
            throw std::invalid_argument("unknown option or bad value: " + key + " " + argv[i + 1]
                                        + " (--seconds S, --rate HZ, --size PX)");
    }
    return o;
}

} // namespace

int main(int argc, char **argv)
{
    try {
        const Options o = parse(argc, argv);
        test::FakeCameraProcess fake(test::fakeSerial("B"));
        hal::GenicamDevice camera(fake.serial());
        camera.setEnum("PixelFormat", "Mono16");
        camera.setNumber("Width", o.size_px);
        camera.setNumber("Height", o.size_px);
        camera.setNumber("ExposureTimeAbs", 1000.0);
        const double rate_hz = o.rate_hz > 0 ? o.rate_hz : camera.numberLimits("AcquisitionFrameRate").second;
        const hal::GenicamFeatureReply rate = camera.setNumber("AcquisitionFrameRate", rate_hz);
        std::printf("genicam_bench: %s, Mono16 %d x %d, AcquisitionFrameRate %.1f Hz (limits %.1f .. %.1f), %.0f s\n",
                    camera.describe().c_str(), o.size_px, o.size_px, rate.applied, rate.min, rate.max, o.seconds);
        camera.startStream(16);
        DetectionOptions detection;
        std::vector<double> search_ms;
        std::uint64_t after = 0;
        std::uint64_t taken = 0;
        const auto start = std::chrono::steady_clock::now();
        const auto end = start + std::chrono::duration<double>(o.seconds);
        while (std::chrono::steady_clock::now() < end) {
            const std::optional<hal::GenicamImage> image = camera.nextImage(after, std::chrono::milliseconds(200));
            if (!image)
                continue;
            after = image->sequence;
            ++taken;
            const auto t0 = std::chrono::steady_clock::now();
            const ImageView16 view{image->pixels.data(), image->width, image->height, image->width, 0, 0};
            const DetectionResult found = detectSpots(view, detection);
            search_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            (void)found;
        }
        const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const hal::GenicamStreamCounters c = camera.counters();
        camera.stopStream();
        std::sort(search_ms.begin(), search_ms.end());
        const auto at = [&](double q) {
            return search_ms.empty() ? 0.0 : search_ms[std::min(search_ms.size() - 1, static_cast<std::size_t>(q * static_cast<double>(search_ms.size())))];
        };
        const double mb_per_s = static_cast<double>(c.completed) * o.size_px * o.size_px * 2.0 / 1e6 / elapsed_s;
        std::printf("stream: %llu complete (%.2f Hz, %.0f MB/s), %llu incomplete, %llu underruns, %llu missing frames, "
                    "%llu missing packets, %llu resend requests, %llu resent\n",
                    static_cast<unsigned long long>(c.completed), static_cast<double>(c.completed) / elapsed_s, mb_per_s,
                    static_cast<unsigned long long>(c.failures), static_cast<unsigned long long>(c.underruns),
                    static_cast<unsigned long long>(c.missing_frames), static_cast<unsigned long long>(c.missing_packets),
                    static_cast<unsigned long long>(c.resend_requests), static_cast<unsigned long long>(c.resent_packets));
        const std::uint64_t drops = c.failures + c.underruns + c.missing_frames;
        std::printf("search: %llu frames searched, %llu replaced before they were taken; detectSpots median %.2f ms, "
                    "p99 %.2f ms, max %.2f ms\n",
                    static_cast<unsigned long long>(taken), static_cast<unsigned long long>(c.superseded), at(0.5), at(0.99),
                    search_ms.empty() ? 0.0 : search_ms.back());
        std::printf("result: %llu drops; the search %s\n", static_cast<unsigned long long>(drops),
                    c.superseded == 0 ? "kept up with every frame" : "did not keep up");
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "genicam_bench: %s\n", e.what());
        return 1;
    }
}
