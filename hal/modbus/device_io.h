#pragma once

#include "hal/modbus/modbus_transport.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace starbench::hal::modbus {

// The requests the Modbus backends share, run on their link's I/O thread.

// Reads every block of a plan into one image.
RegisterImage readBlocks(ModbusTransport &transport, const std::vector<ReadBlock> &blocks);

// A holding quantity and its encoded words.
struct EncodedWrite {
    const Quantity *quantity;
    std::vector<std::uint16_t> words;
};
// Encodes `value` for `q`; a value the register cannot carry becomes a DeviceFault
// naming `device` (the caller's thread sees it before anything is sent).
EncodedWrite encodeForDevice(const std::string &device, const Quantity &q, double value);
// Writes the quantities, one request per run of neighbouring registers.
void writeHolding(ModbusTransport &transport, std::vector<EncodedWrite> writes);
// Writes a command: 1 to its coil, or its value to its holding register.
void sendCommand(ModbusTransport &transport, const CommandRef &command);

// Runs `request`; an exception reply becomes a DeviceFault "<device>: <what> refused:
// Modbus exception N (text)", followed by the device's own fault text when the map has a
// fault code register and it reads non-zero. Other failures pass on to the link.
void refusable(ModbusTransport &transport, const std::string &device, const std::string &what, const RegisterMap &map,
               const std::function<void()> &request);

// The checks before a backend hands out a cached reading taken at `read_at`: throws
// DeviceFault when the link is lost (adding `lost_note`), the device refused the last
// poll, or the reading is older than the link's stale age.
class ModbusLink;
void checkReadingUsable(const ModbusLink &link, std::chrono::steady_clock::time_point read_at,
                        const std::string &lost_note = {});

} // namespace starbench::hal::modbus
