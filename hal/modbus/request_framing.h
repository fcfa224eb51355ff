#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace starbench::hal::modbus {

// Where a Modbus request ends in the bytes a server has buffered so far, found as
// libmodbus finds it (by function code; over TCP by the MBAP header's length), so that a
// server can buffer each connection's bytes and never block on a client that sends a
// request slowly.
struct FrameScan {
    enum class Status { NeedMore, Complete, Bad };
    Status status = Status::NeedMore;
    std::size_t length = 0;  // Complete: the request's bytes, from the first buffered one
    // Bad: why the framing is lost ("protocol identifier 7, expected 0"). Complete: empty,
    // or why the request, though framed, is malformed (to be answered with exception 3).
    std::string why;
};

// The PDU length (function code to the last data byte) of a request whose PDU starts at
// `pdu`, or 0 when more than `available` bytes are needed to tell. Function codes the
// server does not know have a PDU of the function code alone, as for libmodbus.
std::size_t requestPduLength(const std::uint8_t *pdu, std::size_t available);

// A Modbus TCP request (MBAP header and PDU), framed by the MBAP length: Bad for a
// protocol identifier other than 0 or a length field outside 2..254; Complete with `why`
// set for a PDU whose length disagrees with its (known) function code.
FrameScan scanTcpRequest(const std::uint8_t *bytes, std::size_t available);

// A Modbus RTU request (address, PDU, CRC): its length only (Bad past 256 bytes);
// check the CRC with rtuCrcMatches.
FrameScan scanRtuRequest(const std::uint8_t *bytes, std::size_t available);

// CRC-16/MODBUS of `size` bytes (the value whose low byte goes on the wire first).
std::uint16_t modbusCrc16(const std::uint8_t *bytes, std::size_t size);
// Whether an RTU frame of `length` bytes (at least 4) ends in its CRC.
bool rtuCrcMatches(const std::uint8_t *frame, std::size_t length);

} // namespace starbench::hal::modbus
