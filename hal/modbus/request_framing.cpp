#include "hal/modbus/request_framing.h"

#include <modbus.h>

namespace starbench::hal::modbus {
namespace {

constexpr std::size_t kMbapBytes = 7;     // transaction, protocol, length, unit
constexpr std::size_t kRtuCrcBytes = 2;
constexpr std::size_t kMaxTcpLength = 254;  // the MBAP length field: unit + a PDU of at most 253 bytes

} // namespace

std::size_t requestPduLength(const std::uint8_t *pdu, std::size_t available)
{
    if (available < 1)
        return 0;
    const int function = pdu[0];
    // The bytes after the function code that say how long the rest is (libmodbus's
    // compute_meta_length_after_function for an indication).
    std::size_t meta = 0;
    if (function <= MODBUS_FC_WRITE_SINGLE_REGISTER)
        meta = 4;
    else if (function == MODBUS_FC_WRITE_MULTIPLE_COILS || function == MODBUS_FC_WRITE_MULTIPLE_REGISTERS)
        meta = 5;
    else if (function == MODBUS_FC_MASK_WRITE_REGISTER)
        meta = 6;
    else if (function == MODBUS_FC_WRITE_AND_READ_REGISTERS)
        meta = 9;
    std::size_t data = 0;
    if (meta == 5 || meta == 9) {  // a byte count ends the meta part
        if (available < 1 + meta)
            return 0;
        data = pdu[meta];
    }
    return 1 + meta + data;
}

FrameScan scanTcpRequest(const std::uint8_t *bytes, std::size_t available)
{
    if (available < kMbapBytes)
        return {};
    const unsigned protocol = (bytes[2] << 8) | bytes[3];
    const std::size_t length = (static_cast<std::size_t>(bytes[4]) << 8) | bytes[5];
    if (protocol != 0)
        return {FrameScan::Status::Bad, 0, "protocol identifier " + std::to_string(protocol) + ", expected 0"};
    if (length < 2 || length > kMaxTcpLength)
        return {FrameScan::Status::Bad, 0, "MBAP length " + std::to_string(length) + ", expected 2..254"};
    const std::size_t total = kMbapBytes - 1 + length;
    if (available < total)
        return {};
    const std::size_t pdu_bytes = total - kMbapBytes;
    const std::size_t pdu = requestPduLength(bytes + kMbapBytes, pdu_bytes);
    if (pdu == 1)  // a function without a known layout: the MBAP length frames it
        return {FrameScan::Status::Complete, total, {}};
    if (pdu != pdu_bytes)
        return {FrameScan::Status::Complete, total,
                "function " + std::to_string(bytes[kMbapBytes]) + " in a " + std::to_string(pdu_bytes) + "-byte PDU, "
                    + (pdu == 0 ? "too short to say its length" : std::to_string(pdu) + " expected")};
    return {FrameScan::Status::Complete, total, {}};
}

FrameScan scanRtuRequest(const std::uint8_t *bytes, std::size_t available)
{
    if (available < 2)
        return {};
    const std::size_t pdu = requestPduLength(bytes + 1, available - 1);
    if (pdu == 0)
        return {};
    const std::size_t total = 1 + pdu + kRtuCrcBytes;
    if (total > MODBUS_RTU_MAX_ADU_LENGTH)
        return {FrameScan::Status::Bad, 0, "a " + std::to_string(total) + "-byte frame, longer than RTU allows"};
    if (available < total)
        return {};
    return {FrameScan::Status::Complete, total, {}};
}

std::uint16_t modbusCrc16(const std::uint8_t *bytes, std::size_t size)
{
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= bytes[i];
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001) : static_cast<std::uint16_t>(crc >> 1);
    }
    return crc;
}

bool rtuCrcMatches(const std::uint8_t *frame, std::size_t length)
{
    if (length < 4)
        return false;
    const std::uint16_t crc = modbusCrc16(frame, length - kRtuCrcBytes);
    return frame[length - 2] == (crc & 0xFF) && frame[length - 1] == (crc >> 8);
}

} // namespace starbench::hal::modbus
