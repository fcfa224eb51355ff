// Telemetry frame descriptions (hal/telemetry parseFrameDescription): a description or an
// invalid_argument. An accepted one builds a frame of default values that its own decoder
// reads back, and the decoder survives the bytes of the description itself.
#include "fuzz_support.h"

#include "hal/api/device_fault.h"
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/frame_encoder.h"

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace starbench::hal::telemetry;
    const std::string json(reinterpret_cast<const char *>(data), size);
    FrameDescription d;
    try {
        d = parseFrameDescription(json, "fuzz.json");
    } catch (const std::invalid_argument &) {
        return 0;
    }
    std::unique_ptr<FrameDecoder> decoder;
    try {
        decoder = std::make_unique<FrameDecoder>(d);
    } catch (const std::invalid_argument &) {
        return 0;  // attitude.valid naming a value the field cannot have
    }
    std::size_t frames = 0;
    decoder->feed(data, size, [&](const DecodedFrame &) { ++frames; });
    try {
        const std::vector<std::uint8_t> frame = encodeFrame(d, FrameContent{});
        decoder->feed(frame.data(), frame.size(), [&](const DecodedFrame &f) {
            ++frames;
            if (!(f.q_norm > 0.9 && f.q_norm < 1.1))
                std::abort();  // a frame with a stretched quaternion handed on
        });
    } catch (const std::invalid_argument &) {
        // a default value that does not fit its field (an offset beyond the type)
    }
    for (const auto &[name, command] : d.commands) {
        try {
            const auto bytes = encodeCommand(d, name, command.initial ? *command.initial : command.min_value,
                                             std::string());
            std::size_t consumed = 0;
            (void)matchCommand(d, bytes.data(), bytes.size(), &consumed);
        } catch (const starbench::hal::DeviceFault &) {
        }
    }
    return 0;
}
