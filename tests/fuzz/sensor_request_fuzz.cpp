// Star-sensor protocol requests as the server sees them (hal/remote, docs/SENSOR_PROTOCOL.md):
// the input is a stream of messages, each header checked (checkHeader with the request
// limit; a ProtocolError becomes the Error reply the server sends) and carried out by
// dispatchRequest on a small simulated sensor (64 x 64 px, virtual clock). dispatchRequest
// never throws; every reply it makes must decode with the client's decoders.
#include "fuzz_support.h"

#include "hal/remote/sensor_dispatch.h"
#include "hal/remote/sensor_payloads.h"
#include "hal/sim/sim_bench.h"

#include <cmath>
#include <span>
#include <stdexcept>

namespace {

using namespace starbench::hal;
using namespace starbench::hal::remote;

// The client's reading of a reply; anything but a well-formed reply escapes.
void decodeReply(const std::vector<std::uint8_t> &message)
{
    if (message.size() < kHeaderBytes)
        throw std::logic_error("reply shorter than a header");
    const MessageHeader header = readHeader(std::span(message).first(kHeaderBytes));
    checkHeader(header, kMaxReplyPayload);
    const PayloadView payload = std::span(message).subspan(kHeaderBytes);
    if (payload.size() != header.payload_length)
        throw std::logic_error("reply payload length does not match its header");
    double clock_s = 0.0;
    switch (static_cast<MessageType>(header.type)) {
    case MessageType::Ok: PayloadReader(payload, "Ok").finish(); break;
    case MessageType::Info: (void)decodeInfo(payload); break;
    case MessageType::Number: (void)decodeNumber(payload, "Number"); break;
    case MessageType::Frame: (void)decodeFrame(payload, clock_s); break;
    case MessageType::Attitude: (void)decodeAttitude(payload, clock_s); break;
    case MessageType::Error: (void)decodeError(payload); break;
    default: throw std::logic_error("reply of a type the client does not read: " + messageTypeName(header.type));
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    sim::SimConfig config;
    config.optics.width_px = 64;
    config.optics.height_px = 64;
    config.clock = sim::ClockMode::Virtual;
    Bench bench = sim::makeSimulatedBench(config);
    const std::span<const std::uint8_t> input(data, size);
    std::size_t at = 0;
    while (input.size() - at >= kHeaderBytes) {
        const MessageHeader header = readHeader(input.subspan(at, kHeaderBytes));
        at += kHeaderBytes;
        try {
            checkHeader(header, kMaxRequestPayload);
        } catch (const ProtocolError &e) {
            decodeReply(errorMessage(header.request_id, e.code(), e.what()));
            return 0;  // the server closes the connection after a bad header
        }
        if (input.size() - at < header.payload_length)
            return 0;  // the client went away mid-message
        const auto payload = input.subspan(at, header.payload_length);
        at += header.payload_length;
        decodeReply(dispatchRequest(*bench.star_sensor, bench.clock.get(), header, payload));
    }
    return 0;
}
