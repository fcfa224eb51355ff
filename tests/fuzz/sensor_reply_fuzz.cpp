// Star-sensor protocol replies as the client reads them (hal/remote RemoteStarSensor,
// docs/SENSOR_PROTOCOL.md): the input is a stream of reply messages, each header checked
// with the reply limit and its payload decoded by the decoder of its type. The refusal
// is ProtocolError (the client then drops the link).
#include "fuzz_support.h"

#include "hal/remote/sensor_payloads.h"

#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace starbench::hal::remote;
    const std::span<const std::uint8_t> input(data, size);
    std::size_t at = 0;
    try {
        while (input.size() - at >= kHeaderBytes) {
            const MessageHeader header = readHeader(input.subspan(at, kHeaderBytes));
            at += kHeaderBytes;
            checkHeader(header, kMaxReplyPayload);
            if (input.size() - at < header.payload_length)
                return 0;  // the reply is cut short: the client's read times out
            const PayloadView payload = input.subspan(at, header.payload_length);
            at += header.payload_length;
            double clock_s = 0.0;
            switch (static_cast<MessageType>(header.type)) {
            case MessageType::Ok: PayloadReader(payload, "Ok").finish(); break;
            case MessageType::Info: (void)decodeInfo(payload); break;
            case MessageType::Number: (void)decodeNumber(payload, "Number"); break;
            case MessageType::Frame: (void)decodeFrame(payload, clock_s); break;
            case MessageType::Attitude: (void)decodeAttitude(payload, clock_s); break;
            case MessageType::Error: (void)decodeError(payload); break;
            default: (void)messageTypeName(header.type); break;  // "bad reply: <type>, expected ..."
            }
        }
    } catch (const ProtocolError &) {
    }
    return 0;
}
