#include "hal/modbus/link_config.h"

#include <QJsonValue>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace starbench::hal::modbus {

std::chrono::milliseconds LinkConfig::effectiveCommandTimeout() const
{
    if (command_timeout.count() > 0)
        return command_timeout;
    // Every attempt of the command and of the poll that follows it, with their back-offs.
    const auto attempts = static_cast<std::int64_t>(retries + 1);
    const auto backoff = retry_backoff * ((std::int64_t{1} << std::min(retries, 20)) - 1);
    return 2 * (attempts * response_timeout + backoff) + std::chrono::milliseconds(500);
}

double LinkConfig::effectiveStaleAfterS() const
{
    if (stale_after_s > 0.0)
        return stale_after_s;
    return std::max(1.0, 5.0 / poll_rate_hz);
}

std::string LinkConfig::describe() const
{
    if (kind == LinkKind::Tcp)
        return "modbus-tcp " + address + ":" + std::to_string(port) + " unit " + std::to_string(unit_id);
    return "modbus-rtu " + serial_device + " " + std::to_string(baud) + " " + std::to_string(data_bits) + parity
           + std::to_string(stop_bits) + " unit " + std::to_string(unit_id);
}

void LinkConfig::validate(const std::string &source) const
{
    auto fail = [&](const char *key, const std::string &why) {
        throw std::invalid_argument(source + ": " + key + ": " + why);
    };
    if (kind == LinkKind::Tcp) {
        if (address.empty())
            fail("address", "missing");
        if (port < 1 || port > 65535)
            fail("port", "must be 1..65535, got " + std::to_string(port));
    } else {
        if (serial_device.empty())
            fail("device", "missing (the serial device of a modbus-rtu link)");
        if (baud <= 0)
            fail("baud", "must be positive");
        if (parity != 'N' && parity != 'E' && parity != 'O')
            fail("parity", "must be N, E or O");
        if (data_bits < 5 || data_bits > 8)
            fail("data_bits", "must be 5..8");
        if (stop_bits != 1 && stop_bits != 2)
            fail("stop_bits", "must be 1 or 2");
    }
    const int max_unit = kind == LinkKind::Tcp ? 255 : 247;  // RTU addresses above 247 are reserved
    if (unit_id < 0 || unit_id > max_unit)
        fail("unit_id", "must be 0.." + std::to_string(max_unit) + ", got " + std::to_string(unit_id));
    if (response_timeout.count() <= 0)
        fail("response_timeout_ms", "must be positive");
    if (retries < 0 || retries > 10)
        fail("retries", "must be 0..10");
    if (retry_backoff.count() < 0)
        fail("retry_backoff_ms", "must not be negative");
    if (reconnect_backoff_min.count() <= 0)
        fail("reconnect_backoff_min_ms", "must be positive");
    if (reconnect_backoff_max < reconnect_backoff_min)
        fail("reconnect_backoff_max_ms", "must not be below reconnect_backoff_min_ms");
    if (!(poll_rate_hz > 0.0 && poll_rate_hz <= 10000.0))
        fail("poll_rate_hz", "must be in (0, 10000]");
    if (command_timeout.count() < 0)
        fail("command_timeout_ms", "must not be negative");
    if (!(stale_after_s >= 0.0))
        fail("stale_after_s", "must not be negative");
    if (!(heartbeat_timeout_s > 0.0))
        fail("heartbeat_timeout_s", "must be positive");
}

namespace {

void onlyKnownKeys(const QJsonObject &entry, const std::string &source)
{
    static const char *const known[] = {"backend", "address", "port", "unit_id", "register_map", "response_timeout_ms",
                                        "retries", "retry_backoff_ms", "reconnect_backoff_min_ms",
                                        "reconnect_backoff_max_ms", "poll_rate_hz", "command_timeout_ms",
                                        "stale_after_s", "heartbeat_timeout_s", "device", "baud", "parity",
                                        "data_bits", "stop_bits", "limits"};
    for (auto it = entry.begin(); it != entry.end(); ++it)
        if (std::none_of(std::begin(known), std::end(known), [&](const char *k) { return it.key() == QLatin1String(k); }))
            throw std::invalid_argument(source + ": " + it.key().toStdString() + ": unknown key");
}

} // namespace

DeviceEntry parseDeviceEntry(const QJsonObject &entry, const std::string &source)
{
    onlyKnownKeys(entry, source);
    auto fail = [&](const char *key, const std::string &why) {
        throw std::invalid_argument(source + ": " + key + ": " + why);
    };
    auto text = [&](const char *key, bool required) -> std::string {
        const QJsonValue v = entry.value(QLatin1String(key));
        if (v.isUndefined()) {
            if (required)
                fail(key, "missing");
            return {};
        }
        if (!v.isString())
            fail(key, "must be a string");
        return v.toString().toStdString();
    };
    auto number = [&](const char *key, double fallback) {
        const QJsonValue v = entry.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(key, "must be a number");
        return v.toDouble();
    };
    auto integer = [&](const char *key, int fallback) {
        const double v = number(key, fallback);
        if (v != std::floor(v) || std::fabs(v) > 1e9)
            fail(key, "must be an integer");
        return static_cast<int>(v);
    };
    auto millis = [&](const char *key, std::chrono::milliseconds fallback) {
        return std::chrono::milliseconds(integer(key, static_cast<int>(fallback.count())));
    };

    DeviceEntry d;
    LinkConfig &c = d.link;
    const std::string backend = text("backend", true);
    if (backend == "modbus-tcp")
        c.kind = LinkKind::Tcp;
    else if (backend == "modbus-rtu")
        c.kind = LinkKind::Rtu;
    else
        fail("backend", "unknown backend \"" + backend + "\" (expected modbus-tcp or modbus-rtu)");
    d.register_map = text("register_map", true);
    if (c.kind == LinkKind::Tcp) {
        c.address = text("address", true);
        c.port = integer("port", 502);
    } else {
        c.serial_device = text("device", true);
        c.baud = integer("baud", c.baud);
        const std::string parity = text("parity", false);
        if (parity.size() > 1)
            fail("parity", "must be N, E or O");
        if (!parity.empty())
            c.parity = parity[0];
        c.data_bits = integer("data_bits", c.data_bits);
        c.stop_bits = integer("stop_bits", c.stop_bits);
    }
    c.unit_id = integer("unit_id", c.unit_id);
    c.response_timeout = millis("response_timeout_ms", c.response_timeout);
    c.retries = integer("retries", c.retries);
    c.retry_backoff = millis("retry_backoff_ms", c.retry_backoff);
    c.reconnect_backoff_min = millis("reconnect_backoff_min_ms", c.reconnect_backoff_min);
    c.reconnect_backoff_max = millis("reconnect_backoff_max_ms", c.reconnect_backoff_max);
    c.poll_rate_hz = number("poll_rate_hz", c.poll_rate_hz);
    c.command_timeout = millis("command_timeout_ms", c.command_timeout);
    c.stale_after_s = number("stale_after_s", c.stale_after_s);
    c.heartbeat_timeout_s = number("heartbeat_timeout_s", c.heartbeat_timeout_s);
    c.validate(source);
    if (entry.contains(QLatin1String("limits")))
        d.limits = parseStaticLimits(entry.value(QLatin1String("limits")), source, "limits");
    return d;
}

} // namespace starbench::hal::modbus
