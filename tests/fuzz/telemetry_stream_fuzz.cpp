// The telemetry decoder on any byte stream, in two formats (simd-attitude: fixed length,
// CRC-16; the peer format: length field, escapes, CRC-16/MODBUS, a star block): it never
// reads past a frame, never hands on a frame whose check fails, and its counters add up.
#include "fuzz_support.h"

#include "hal/telemetry/frame_decoder.h"

#include <cstdlib>

namespace {

using namespace starbench::hal::telemetry;

const char *kPeer = R"({"schema": "starbench.telemetry", "version": 1, "name": "peer", "byte_order": "little",
  "detector": {"width_px": 1024, "height_px": 1024, "field_of_view_deg": 15.0},
  "framing": {"sync": "7E", "length": {"at": 1, "type": "u8", "adds": 2, "min": 31, "max": 67},
              "escape": {"marker": "7D", "xor": "20"}},
  "check": {"algorithm": "crc16-modbus", "from": 1, "byte_order": "little"},
  "fields": [{"name": "valid_flag", "at": 3, "type": "u8", "bits": [0, 1]},
             {"name": "seconds", "at": 4, "type": "u32"}, {"name": "subseconds", "at": 8, "type": "u16"},
             {"name": "q", "at": 10, "type": "quaternion", "element": "f32", "order": "xyzw"},
             {"name": "stars_sent", "at": 28, "type": "u8"}],
  "stars": {"count": "stars_sent", "at": 29, "stride": 6, "max": 6,
            "fields": [{"name": "x_px", "at": 0, "type": "i16"}, {"name": "y_px", "at": 2, "type": "i16"}]},
  "attitude": {"quaternion": "q", "valid": {"field": "valid_flag", "in": [1]},
               "time": {"seconds": "seconds", "subseconds": "subseconds", "per_second": 65536}}})";

void run(const FrameDescription &d, const std::uint8_t *data, std::size_t size)
{
    FrameDecoder decoder(d);
    std::size_t frames = 0;
    // in two pieces, to cross the piece boundary anywhere
    const std::size_t half = size ? data[0] % (size + 1) : 0;
    auto sink = [&](const DecodedFrame &f) {
        ++frames;
        if (f.length < d.framing.min_length || f.length > d.framing.max_length)
            std::abort();
        if (d.stars && f.stars.size() > d.stars->max_stars)
            std::abort();
    };
    decoder.feed(data, half, sink);
    decoder.feed(data + half, size - half, sink);
    const DecoderCounters &c = decoder.counters();
    if (c.frames_good != frames ||
        c.frames_bad != c.bad_check + c.bad_length + c.bad_truncated + c.bad_layout + c.bad_value)
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const FrameDescription simd = loadNamedDescription("simd-attitude");
    static const FrameDescription peer = parseFrameDescription(kPeer, "peer");
    run(simd, data, size);
    run(peer, data, size);
    return 0;
}
