#pragma once

#include "hal/modbus/register_map.h"

#include <QJsonObject>
#include <chrono>
#include <optional>
#include <string>

namespace starbench::hal::modbus {

enum class LinkKind { Tcp, Rtu };
// The bench file's backend names of the two links.
inline constexpr json::EnumNames<LinkKind, 2> kLinkKindNames{{{
    {LinkKind::Tcp, "modbus-tcp"},
    {LinkKind::Rtu, "modbus-rtu"},
}}};

// How to reach one Modbus device and how hard to try. The defaults suit a device on
// the lab network answering in a few milliseconds.
struct LinkConfig {
    LinkKind kind = LinkKind::Tcp;
    // Modbus TCP: host name or address, and port.
    std::string address = "127.0.0.1";
    int port = 502;
    // Modbus RTU: serial device, baud rate, parity 'N', 'E' or 'O', data and stop bits.
    std::string serial_device;
    int baud = 19200;
    char parity = 'E';
    int data_bits = 8;
    int stop_bits = 1;

    int unit_id = 1;
    std::chrono::milliseconds response_timeout{250};   // per request (also the TCP connect timeout)
    int retries = 2;                                    // further attempts after a failed request
    std::chrono::milliseconds retry_backoff{20};        // before the first retry; doubles for each next one
    std::chrono::milliseconds reconnect_backoff_min{100};  // after the link is lost; doubles up to the max
    std::chrono::milliseconds reconnect_backoff_max{2000};
    double poll_rate_hz = 20.0;                         // status and position reads
    // How long a caller waits for a command's acknowledgement; 0: long enough for every
    // retry of one request plus a poll.
    std::chrono::milliseconds command_timeout{0};
    // A cached reading older than this is not handed out (status() throws); 0: five
    // poll periods, at least one second.
    double stale_after_s = 0.0;
    // A turntable whose heartbeat register has not changed for this long reads as faulted.
    double heartbeat_timeout_s = 1.0;

    std::chrono::milliseconds effectiveCommandTimeout() const;
    double effectiveStaleAfterS() const;
    // "modbus-tcp 127.0.0.1:1502 unit 1" or "modbus-rtu /dev/ttyUSB0 19200 8E1 unit 3".
    std::string describe() const;
    // Throws json::JsonFieldError "SOURCE: PATH.key: expected ..., got ..." for the first
    // field out of range.
    void validate(const std::string &source, const std::string &path = {}) const;
};

// One device of a bench configuration: its link, its register map's name or path, and
// for a turntable the soft limits of the bench it is mounted on.
struct DeviceEntry {
    LinkConfig link;
    std::string register_map;
    std::optional<StaticLimits> limits;  // "limits": {rotation_min_deg, ...}
};

// Reads {"backend":"modbus-tcp","address":"127.0.0.1","port":1502,"unit_id":1,
// "register_map":"turntable-sim"} (and the optional tuning keys of LinkConfig, in
// milliseconds and hertz: response_timeout_ms, retries, retry_backoff_ms,
// reconnect_backoff_min_ms, reconnect_backoff_max_ms, poll_rate_hz, command_timeout_ms,
// stale_after_s, heartbeat_timeout_s; for "modbus-rtu": device, baud, parity, data_bits,
// stop_bits; for a turntable, "limits" as in a register map). Throws std::invalid_argument
// (json::JsonFieldError) naming `source` and the key under `path` ("devices.turntable").
DeviceEntry parseDeviceEntry(const QJsonObject &entry, const std::string &source, const std::string &path = {});

} // namespace starbench::hal::modbus
