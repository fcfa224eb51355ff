#include "hal/modbus/link_config.h"

#include "core/json/json_reader.h"
#include "hal/modbus/register_map.h"

#include <algorithm>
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

void LinkConfig::validate(const std::string &source, const std::string &path) const
{
    auto fail = [&](const char *key, const std::string &expected, const std::string &got) {
        throw json::JsonFieldError(source, json::keyPath(path, key), expected, got);
    };
    const auto number = [](auto value) { return json::formatNumber(double(value)); };
    if (kind == LinkKind::Tcp) {
        if (address.empty())
            fail("address", "a host name or IP address", "nothing");
        if (port < 1 || port > 65535)
            fail("port", "a whole number in 1 .. 65535", number(port));
    } else {
        if (serial_device.empty())
            fail("device", "the serial device of a modbus-rtu link", "nothing");
        if (baud <= 0)
            fail("baud", "a whole number above 0", number(baud));
        if (parity != 'N' && parity != 'E' && parity != 'O')
            fail("parity", "one of N, E, O", "\"" + std::string(1, parity) + "\"");
        if (data_bits < 5 || data_bits > 8)
            fail("data_bits", "a whole number in 5 .. 8", number(data_bits));
        if (stop_bits != 1 && stop_bits != 2)
            fail("stop_bits", "1 or 2", number(stop_bits));
    }
    const int max_unit = kind == LinkKind::Tcp ? 255 : 247;  // RTU addresses above 247 are reserved
    if (unit_id < 0 || unit_id > max_unit)
        fail("unit_id", "a whole number in 0 .. " + std::to_string(max_unit), number(unit_id));
    if (response_timeout.count() <= 0)
        fail("response_timeout_ms", "a whole number above 0 ms", number(response_timeout.count()));
    if (retries < 0 || retries > 10)
        fail("retries", "a whole number in 0 .. 10", number(retries));
    if (retry_backoff.count() < 0)
        fail("retry_backoff_ms", "a whole number at least 0 ms", number(retry_backoff.count()));
    if (reconnect_backoff_min.count() <= 0)
        fail("reconnect_backoff_min_ms", "a whole number above 0 ms", number(reconnect_backoff_min.count()));
    if (reconnect_backoff_max < reconnect_backoff_min)
        fail("reconnect_backoff_max_ms",
             "a whole number at least reconnect_backoff_min_ms (" + number(reconnect_backoff_min.count()) + " ms)",
             number(reconnect_backoff_max.count()));
    if (!(poll_rate_hz > 0.0 && poll_rate_hz <= 10000.0))
        fail("poll_rate_hz", "a number in 0 .. 10000 Hz (0 excluded)", number(poll_rate_hz));
    if (command_timeout.count() < 0)
        fail("command_timeout_ms", "a whole number at least 0 ms", number(command_timeout.count()));
    if (!(stale_after_s >= 0.0))
        fail("stale_after_s", "a number at least 0 s", number(stale_after_s));
    if (!(heartbeat_timeout_s > 0.0))
        fail("heartbeat_timeout_s", "a number above 0 s", number(heartbeat_timeout_s));
}

DeviceEntry parseDeviceEntry(const QJsonObject &entry, const std::string &source, const std::string &path)
{
    json::JsonObjectReader r(entry, source, path);
    r.refuseUnknown({"backend", "address", "port", "unit_id", "register_map", "response_timeout_ms", "retries",
                     "retry_backoff_ms", "reconnect_backoff_min_ms", "reconnect_backoff_max_ms", "poll_rate_hz",
                     "command_timeout_ms", "stale_after_s", "heartbeat_timeout_s", "device", "baud", "parity",
                     "data_bits", "stop_bits", "limits"});
    // Whole numbers here; their ranges are validate()'s.
    const json::Range wide = json::Range::between(-1e9, 1e9);
    auto integer = [&](const char *key, int fallback) { return r.optionalInteger(key, wide).value_or(fallback); };
    auto millis = [&](const char *key, std::chrono::milliseconds fallback) {
        return std::chrono::milliseconds(integer(key, static_cast<int>(fallback.count())));
    };

    DeviceEntry d;
    LinkConfig &c = d.link;
    c.kind = r.choice("backend", kLinkKindNames);
    d.register_map = r.string("register_map");
    if (c.kind == LinkKind::Tcp) {
        c.address = r.string("address");
        c.port = integer("port", 502);
    } else {
        c.serial_device = r.string("device");
        c.baud = integer("baud", c.baud);
        const std::string parity = r.optionalString("parity").value_or("");
        if (parity.size() > 1)
            r.fail("parity", "one of N, E, O", "\"" + parity + "\"");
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
    c.poll_rate_hz = r.optionalNumber("poll_rate_hz").value_or(c.poll_rate_hz);
    c.command_timeout = millis("command_timeout_ms", c.command_timeout);
    c.stale_after_s = r.optionalNumber("stale_after_s").value_or(c.stale_after_s);
    c.heartbeat_timeout_s = r.optionalNumber("heartbeat_timeout_s").value_or(c.heartbeat_timeout_s);
    c.validate(source, path);
    if (r.has("limits"))
        d.limits = parseStaticLimits(r.take("limits"), source, r.pathOf("limits"));
    return d;
}

} // namespace starbench::hal::modbus
