#pragma once

#include "hal/modbus/modbus_server.h"

#include <cstdint>

namespace starbench::hal::modbus {

// Decodes a write request (functions 5, 6, 15, 16) whose function code sits at
// `query[header_length]`. Returns -1 for a request that writes nothing, 0 with `request`
// filled, or the Modbus exception code for a malformed write or one outside `bank`.
int decodeWriteRequest(const std::uint8_t *query, int length, int header_length, const RegisterBank &bank,
                       WriteRequest &request);

} // namespace starbench::hal::modbus
