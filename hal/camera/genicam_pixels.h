#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string_view>
#include <vector>

namespace starbench::hal {

// A GenICam image buffer's samples as 16-bit values in the camera's own ADU (no scaling):
// Mono8 0 .. 255, Mono12 and the packed 12-bit formats 0 .. 4095, Mono16 as sent.
//   Mono8, Mono16 (little endian), Mono12 (16-bit little-endian containers)
//   Mono12p       (PFNC: two pixels in three bytes, least significant bits first)
//   Mono12Packed  (GigE Vision: the two high bytes first, the low nibbles shared in between)
// Throws std::invalid_argument naming the format when it is unknown or `size` is short of
// width x height samples.
std::vector<std::uint16_t> unpackGenicamPixels(std::string_view format, const std::uint8_t *data, std::size_t size,
                                               int width, int height);

// The bytes width x height pixels take in that format (packed formats round up).
std::size_t genicamImageBytes(std::string_view format, int width, int height);

// Carries a camera's own timestamps onto the bench clock. A device stamps the start of
// the exposure; the frame reaches the host no sooner than the exposure's end. So for each
// frame, arrival - stamp - exposure is the clock offset plus the link's latency, and its
// minimum over the recent frames is the offset with the least latency in it. A minimum
// over a window (not the whole life) follows a device clock that drifts. Times mapped so
// never come after the frame's arrival less its exposure.
class DeviceClockMap {
public:
    explicit DeviceClockMap(std::size_t window = 256) : window_(window) {}

    // One frame's device stamp (ns; 0: the device does not stamp), its arrival on the
    // bench clock and its exposure. Returns the bench time its exposure started.
    double exposureStartS(std::uint64_t device_ns, double arrival_bench_s, double exposure_s);
    // The current offset (bench - device), s; 0 before any stamped frame.
    double offsetS() const { return offset_s_; }
    // arrival - exposure - mapped start of the latest frame: the latency left in the map.
    double lastLatencyS() const { return last_latency_s_; }

private:
    std::size_t window_;
    std::deque<double> offsets_;  // arrival - stamp - exposure, newest last
    double offset_s_ = 0.0;
    double last_latency_s_ = 0.0;
};

} // namespace starbench::hal
