#include "hal/remote/sensor_dispatch.h"

#include "hal/api/device_fault.h"
#include "hal/remote/sensor_payloads.h"

#include <cmath>

namespace starbench::hal::remote {
namespace {

void expectEmpty(std::span<const std::uint8_t> payload, std::uint16_t type)
{
    PayloadReader(payload, messageTypeName(type)).finish();
}

Payload reply(StarSensor &sensor, const Clock *clock, MessageType type, std::span<const std::uint8_t> payload, MessageType &reply_type)
{
    const auto raw = static_cast<std::uint16_t>(type);
    const auto now_s = [clock] { return clock ? clock->nowS() : std::nan(""); };
    reply_type = MessageType::Ok;
    switch (type) {
    case MessageType::GetInfo:
        expectEmpty(payload, raw);
        reply_type = MessageType::Info;
        return encodeInfo(sensor.info());
    case MessageType::SetExposure:
        sensor.setExposure(decodeNumber(payload, "SetExposure"));
        return {};
    case MessageType::GetExposure:
        expectEmpty(payload, raw);
        reply_type = MessageType::Number;
        return encodeNumber(sensor.exposureMs());
    case MessageType::SetGain:
        sensor.setGain(decodeNumber(payload, "SetGain"));
        return {};
    case MessageType::GetGain:
        expectEmpty(payload, raw);
        reply_type = MessageType::Number;
        return encodeNumber(sensor.gainEPerAdu());
    case MessageType::CaptureFull: {
        expectEmpty(payload, raw);
        reply_type = MessageType::Frame;
        const Frame frame = sensor.captureFull();
        return encodeFrame(frame, now_s());
    }
    case MessageType::CaptureWindow: {
        const PixelWindow window = decodeWindow(payload);
        reply_type = MessageType::Frame;
        const Frame frame = sensor.captureWindow(window);
        return encodeFrame(frame, now_s());
    }
    case MessageType::GetTemperature:
        expectEmpty(payload, raw);
        reply_type = MessageType::Number;
        return encodeNumber(sensor.temperatureC());
    case MessageType::SetAttitudeRate:
        sensor.setAttitudeRate(decodeNumber(payload, "SetAttitudeRate"));
        return {};
    case MessageType::GetAttitudeRate:
        expectEmpty(payload, raw);
        reply_type = MessageType::Number;
        return encodeNumber(sensor.attitudeRateHz());
    case MessageType::NextAttitude: {
        expectEmpty(payload, raw);
        reply_type = MessageType::Attitude;
        const AttitudeSample sample = sensor.nextAttitude();
        return encodeAttitude(sample, now_s());
    }
    default:
        break;
    }
    throw ProtocolError(ErrorCode::UnknownType, messageTypeName(raw) + " is not a request of protocol version "
                                                    + std::to_string(kProtocolVersion));
}

} // namespace

std::vector<std::uint8_t> errorMessage(std::uint32_t request_id, ErrorCode code, const std::string &text)
{
    return encodeMessage(MessageType::Error, request_id, encodeError({code, text}));
}

std::vector<std::uint8_t> dispatchRequest(StarSensor &sensor, const Clock *clock, const MessageHeader &header,
                                          std::span<const std::uint8_t> payload)
{
    try {
        if (!isRequest(header.type))
            throw ProtocolError(ErrorCode::UnknownType, messageTypeName(header.type) + " is not a request of protocol version "
                                                            + std::to_string(kProtocolVersion));
        MessageType reply_type = MessageType::Ok;
        const Payload body = reply(sensor, clock, static_cast<MessageType>(header.type), payload, reply_type);
        return encodeMessage(reply_type, header.request_id, body);
    } catch (const ProtocolError &e) {
        return errorMessage(header.request_id, e.code(), e.what());
    } catch (const DeviceFault &e) {
        return errorMessage(header.request_id, ErrorCode::DeviceFault, e.what());
    } catch (const std::exception &e) {
        return errorMessage(header.request_id, ErrorCode::ServerFailure, e.what());
    }
}

} // namespace starbench::hal::remote
