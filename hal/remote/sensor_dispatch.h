#pragma once

#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/remote/sensor_protocol.h"

#include <span>
#include <vector>

namespace starbench::hal::remote {

// The whole reply message (header and payload) to one request whose header passed
// checkHeader, carried out on `sensor`. Never throws for what a client sent: a
// DeviceFault becomes an Error reply with its text, a malformed payload or a type that
// is not a request an Error naming it, any other failure an Error(ServerFailure).
std::vector<std::uint8_t> dispatchRequest(StarSensor &sensor, const Clock *clock, const MessageHeader &header,
                                          std::span<const std::uint8_t> payload);

// An Error reply message.
std::vector<std::uint8_t> errorMessage(std::uint32_t request_id, ErrorCode code, const std::string &text);

} // namespace starbench::hal::remote
