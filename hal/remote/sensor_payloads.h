#pragma once

// The payloads of the star-sensor protocol's messages (docs/SENSOR_PROTOCOL.md), each
// encoded and decoded here. A decoder throws ProtocolError(Malformed) naming the
// message and what was wrong: too short, bytes left over, a bad flag or size.
#include "hal/api/star_sensor.h"
#include "hal/remote/sensor_protocol.h"

#include <span>
#include <string>
#include <vector>

namespace starbench::hal::remote {

using Payload = std::vector<std::uint8_t>;
using PayloadView = std::span<const std::uint8_t>;

// SetExposure, SetGain, SetAttitudeRate requests; Number replies.
Payload encodeNumber(double value);
double decodeNumber(PayloadView payload, const std::string &what);

// CaptureWindow requests.
Payload encodeWindow(const PixelWindow &window);
PixelWindow decodeWindow(PayloadView payload);

Payload encodeInfo(const SensorInfo &info);
SensorInfo decodeInfo(PayloadView payload);

// Frame and Attitude replies end with `clock_s`, the sensor's clock when the reply was
// made (NaN when the server has none), so that a client can carry the timestamps over
// to its own clock. The pixel count must be width * height of the region (else Malformed).
Payload encodeFrame(const Frame &frame, double clock_s);
Frame decodeFrame(PayloadView payload, double &clock_s);

Payload encodeAttitude(const AttitudeSample &sample, double clock_s);
AttitudeSample decodeAttitude(PayloadView payload, double &clock_s);

// Error replies: a code and a UTF-8 text of at most kMaxErrorText bytes (longer texts
// are cut when encoded).
struct ErrorReply {
    ErrorCode code = ErrorCode::ServerFailure;
    std::string text;
};
Payload encodeError(const ErrorReply &error);
ErrorReply decodeError(PayloadView payload);

} // namespace starbench::hal::remote
