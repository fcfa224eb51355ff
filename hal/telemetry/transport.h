#pragma once

// The byte links a sensor's telemetry arrives on: a serial port (termios: baud, parity,
// data and stop bits; a pseudo-terminal too), UDP (datagrams on a bound port; commands go
// to the configured peer, or to the last sender) and TCP (a connection to the sensor).
//
// Threading: read() from one thread (the sensor's reader), write() from any other; the
// two do not share state beyond the descriptor.
#include <QJsonObject>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace starbench::hal::telemetry {

struct TransportConfig {
    enum class Kind { Serial, Udp, Tcp } kind = Kind::Serial;
    // serial
    std::string device;  // /dev/ttyUSB0, /dev/pts/N
    int baud = 115200;
    char parity = 'N';   // N, E, O
    int data_bits = 8;
    int stop_bits = 1;
    // udp: the local port to listen on (bind_address, default all); peer for commands.
    // tcp: the sensor's address and port.
    std::string address;
    int port = 0;
    std::string bind_address = "0.0.0.0";
    std::string peer_address;
    int peer_port = 0;
    std::string describe() const;
};

// Reads a "transport" object: {"kind": "serial", "device": ..., "baud": ..., "parity": "N",
// "data_bits": 8, "stop_bits": 1} | {"kind": "udp", "port": ..., "bind": ..., "peer": "host:port"}
// | {"kind": "tcp", "address": ..., "port": ...}, with core/json's reader. Throws
// json::JsonFieldError "SOURCE: PATH.key: expected ..., got ...".
TransportConfig parseTransport(const QJsonObject &object, const std::string &source, const std::string &path);

class Transport {
public:
    virtual ~Transport() = default;
    // Up to `size` bytes; 0 when nothing came within `timeout`. Throws DeviceFault
    // (Unreachable) when the link is closed or fails (a pulled cable, a closed pty).
    virtual std::size_t read(std::uint8_t *data, std::size_t size, std::chrono::milliseconds timeout) = 0;
    // Throws DeviceFault when the bytes cannot be sent.
    virtual void write(const std::uint8_t *data, std::size_t size) = 0;
    // Unblocks a read() in progress and makes every later one throw; callable from any thread.
    virtual void shutdown() = 0;
    virtual std::string describe() const = 0;
};

// Opens the link; throws DeviceFault (Unreachable) naming it when it cannot be opened.
std::unique_ptr<Transport> openTransport(const TransportConfig &config);

} // namespace starbench::hal::telemetry
