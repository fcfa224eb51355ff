#include "hal/modbus/request_decode.h"

#include <modbus.h>

namespace starbench::hal::modbus {
namespace {
std::uint16_t word16(const std::uint8_t *p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }
} // namespace

int decodeWriteRequest(const std::uint8_t *query, int length, int h, const RegisterBank &bank, WriteRequest &request)
{
    const int function = query[h];
    auto fits = [&](Table t, int address, int count) { return address + count <= bank.size(t); };
    if (length < h + 5)
        return function == MODBUS_FC_WRITE_SINGLE_COIL || function == MODBUS_FC_WRITE_SINGLE_REGISTER
                       || function == MODBUS_FC_WRITE_MULTIPLE_COILS || function == MODBUS_FC_WRITE_MULTIPLE_REGISTERS
                   ? MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE
                   : -1;
    request.address = word16(query + h + 1);
    switch (function) {
    case MODBUS_FC_WRITE_SINGLE_COIL: {
        const std::uint16_t v = word16(query + h + 3);
        if (v != 0xFF00 && v != 0x0000)
            return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
        request.table = Table::Coil;
        request.values = {static_cast<std::uint16_t>(v == 0xFF00 ? 1 : 0)};
        break;
    }
    case MODBUS_FC_WRITE_SINGLE_REGISTER:
        request.table = Table::Holding;
        request.values = {word16(query + h + 3)};
        break;
    case MODBUS_FC_WRITE_MULTIPLE_COILS: {
        const int count = word16(query + h + 3);
        if (count < 1 || count > MODBUS_MAX_WRITE_BITS || length < h + 6 + (count + 7) / 8)
            return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
        request.table = Table::Coil;
        for (int i = 0; i < count; ++i)
            request.values.push_back(static_cast<std::uint16_t>((query[h + 6 + i / 8] >> (i % 8)) & 1));
        break;
    }
    case MODBUS_FC_WRITE_MULTIPLE_REGISTERS: {
        const int count = word16(query + h + 3);
        if (count < 1 || count > MODBUS_MAX_WRITE_REGISTERS || length < h + 6 + 2 * count)
            return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
        request.table = Table::Holding;
        for (int i = 0; i < count; ++i)
            request.values.push_back(word16(query + h + 6 + 2 * i));
        break;
    }
    case MODBUS_FC_MASK_WRITE_REGISTER:
    case MODBUS_FC_WRITE_AND_READ_REGISTERS:
        return MODBUS_EXCEPTION_ILLEGAL_FUNCTION;  // the simulated instruments do not take them
    default:
        return -1;
    }
    if (!fits(request.table, request.address, static_cast<int>(request.values.size())))
        return MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS;
    return 0;
}

} // namespace starbench::hal::modbus
