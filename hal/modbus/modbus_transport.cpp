#include "hal/modbus/modbus_transport.h"

#include "hal/modbus/register_codec.h"

#include <cerrno>
#include <cstring>
#include <modbus.h>
#include <poll.h>
#include <unistd.h>

namespace starbench::hal::modbus {
namespace {

modbus_t *asContext(void *p) { return static_cast<modbus_t *>(p); }

} // namespace

ModbusTransport::ModbusTransport(const LinkConfig &config) : config_(config)
{
    modbus_t *ctx = nullptr;
    if (config.kind == LinkKind::Tcp)
        ctx = modbus_new_tcp_pi(config.address.c_str(), std::to_string(config.port).c_str());
    else
        ctx = modbus_new_rtu(config.serial_device.c_str(), config.baud, config.parity, config.data_bits,
                             config.stop_bits);
    if (!ctx)
        throw ModbusError(ModbusError::Kind::Connection, 0,
                          "cannot set up " + config.describe() + ": " + modbus_strerror(errno));
    modbus_set_slave(ctx, config.unit_id);
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(config.response_timeout).count();
    modbus_set_response_timeout(ctx, static_cast<std::uint32_t>(us / 1000000), static_cast<std::uint32_t>(us % 1000000));
    modbus_set_error_recovery(ctx, MODBUS_ERROR_RECOVERY_NONE);  // the link retries and reconnects itself
    ctx_ = ctx;
}

ModbusTransport::~ModbusTransport()
{
    close();
    modbus_free(asContext(ctx_));
}

void ModbusTransport::connect()
{
    if (connected_)
        return;
    if (modbus_connect(asContext(ctx_)) == -1) {
        const int err = errno;
        modbus_close(asContext(ctx_));
        // libmodbus leaves errno at EINPROGRESS when its connect wait runs out: a host that
        // does not answer, or a server that has stopped taking connections (a frozen process).
        const std::string why =
            err == EINPROGRESS
                ? "no answer within " + std::to_string(config_.response_timeout.count()) + " ms (connect timed out)"
                : std::string(modbus_strerror(err));
        throw ModbusError(ModbusError::Kind::Connection, 0, "cannot connect to " + config_.describe() + ": " + why);
    }
    connected_ = true;
}

void ModbusTransport::close()
{
    if (connected_)
        modbus_close(asContext(ctx_));
    connected_ = false;
}

void ModbusTransport::fail(const std::string &what)
{
    const int err = errno;
    if (err > MODBUS_ENOBASE && err < EMBBADCRC) {
        const int code = err - MODBUS_ENOBASE;
        throw ModbusError(ModbusError::Kind::Exception, code,
                          what + ": Modbus exception " + std::to_string(code) + " (" + exceptionText(code) + ")");
    }
    if (err == ETIMEDOUT) {
        // A reply that arrives late would be taken for the next one's: start clean.
        if (config_.kind == LinkKind::Tcp)
            close();
        else
            drainSerialLine();
        throw ModbusError(ModbusError::Kind::Timeout, 0,
                          what + ": no reply within " + std::to_string(config_.response_timeout.count()) + " ms (timeout)");
    }
    if (err == EMBBADDATA || err == EMBBADCRC || err == EMBBADEXC || err == EMBUNKEXC || err == EMBMDATA
        || err == EMBBADSLAVE) {
        if (config_.kind == LinkKind::Rtu)
            drainSerialLine();  // the rest of a garbled or stale reply may still be coming
        close();
        throw ModbusError(ModbusError::Kind::BadReply, 0, what + ": invalid reply (" + modbus_strerror(err) + ")");
    }
    close();
    throw ModbusError(ModbusError::Kind::Connection, 0, what + ": " + modbus_strerror(err));
}

void ModbusTransport::drainSerialLine()
{
    // RTU replies carry no transaction identifier: whatever is still on the line after a
    // failure would be read as the next request's reply. Discard it until the line has
    // been quiet for a while, for at most one response timeout.
    const int fd = modbus_get_socket(asContext(ctx_));
    if (fd < 0)
        return;
    constexpr int kQuietMs = 30;
    const auto deadline = std::chrono::steady_clock::now() + config_.response_timeout;
    std::uint8_t discarded[256];
    while (std::chrono::steady_clock::now() < deadline) {
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, kQuietMs) <= 0 || ::read(fd, discarded, sizeof discarded) <= 0)
            break;
    }
    modbus_flush(asContext(ctx_));
}

std::vector<std::uint16_t> ModbusTransport::readRegisters(Table table, int address, int count)
{
    if (!connected_)
        throw ModbusError(ModbusError::Kind::Connection, 0, "not connected to " + config_.describe());
    std::vector<std::uint16_t> out(static_cast<std::size_t>(count));
    const int rc = table == Table::Holding ? modbus_read_registers(asContext(ctx_), address, count, out.data())
                                           : modbus_read_input_registers(asContext(ctx_), address, count, out.data());
    if (rc != count)
        fail("read of " + std::to_string(count) + " " + tableName(table) + " registers at " + std::to_string(address));
    return out;
}

std::vector<bool> ModbusTransport::readBits(Table table, int address, int count)
{
    if (!connected_)
        throw ModbusError(ModbusError::Kind::Connection, 0, "not connected to " + config_.describe());
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(count));
    const int rc = table == Table::Coil ? modbus_read_bits(asContext(ctx_), address, count, raw.data())
                                        : modbus_read_input_bits(asContext(ctx_), address, count, raw.data());
    if (rc != count)
        fail("read of " + std::to_string(count) + " " + tableName(table) + "s at " + std::to_string(address));
    return {raw.begin(), raw.end()};
}

void ModbusTransport::writeRegisters(int address, std::span<const std::uint16_t> values)
{
    if (!connected_)
        throw ModbusError(ModbusError::Kind::Connection, 0, "not connected to " + config_.describe());
    const int n = static_cast<int>(values.size());
    const int rc = n == 1 ? modbus_write_register(asContext(ctx_), address, values[0])
                          : modbus_write_registers(asContext(ctx_), address, n, values.data());
    if (rc != n)
        fail("write of " + std::to_string(n) + " holding registers at " + std::to_string(address));
}

void ModbusTransport::writeCoil(int address, bool value)
{
    if (!connected_)
        throw ModbusError(ModbusError::Kind::Connection, 0, "not connected to " + config_.describe());
    if (modbus_write_bit(asContext(ctx_), address, value ? 1 : 0) != 1)
        fail("write of coil " + std::to_string(address));
}

} // namespace starbench::hal::modbus
