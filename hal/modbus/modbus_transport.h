#pragma once

#include "hal/modbus/link_config.h"
#include "hal/modbus/register_map.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench::hal::modbus {

// A failed Modbus request, by what went wrong: the device's exception reply (the link
// works, the device refused), no reply in time, a broken connection, or a reply that
// does not match the request.
class ModbusError : public std::runtime_error {
public:
    enum class Kind { Exception, Timeout, Connection, BadReply };
    ModbusError(Kind kind, int exception_code, const std::string &text)
        : std::runtime_error(text), kind_(kind), exception_code_(exception_code)
    {
    }
    Kind kind() const { return kind_; }
    int exceptionCode() const { return exception_code_; }  // 0 unless kind() == Exception

private:
    Kind kind_;
    int exception_code_;
};

// One libmodbus client context (TCP or RTU) and the requests on it, failures thrown as
// ModbusError with a readable text. Not thread-safe: a link's I/O thread owns it.
class ModbusTransport {
public:
    explicit ModbusTransport(const LinkConfig &config);
    ~ModbusTransport();
    ModbusTransport(const ModbusTransport &) = delete;
    ModbusTransport &operator=(const ModbusTransport &) = delete;

    void connect();
    void close();
    bool isConnected() const { return connected_; }

    std::vector<std::uint16_t> readRegisters(Table table, int address, int count);
    std::vector<bool> readBits(Table table, int address, int count);
    // One holding register (function 6) or several (16).
    void writeRegisters(int address, std::span<const std::uint16_t> values);
    void writeCoil(int address, bool value);

private:
    [[noreturn]] void fail(const std::string &what);
    void drainSerialLine();

    LinkConfig config_;
    void *ctx_ = nullptr;  // modbus_t; libmodbus stays out of this header
    bool connected_ = false;
};

} // namespace starbench::hal::modbus
