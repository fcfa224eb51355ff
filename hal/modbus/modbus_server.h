#pragma once

#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench::hal::modbus {

// A write request to a served unit, as decoded from functions 5, 6, 15 and 16.
struct WriteRequest {
    Table table = Table::Holding;        // Coil or Holding
    int address = 0;
    std::vector<std::uint16_t> values;  // register values, or 0/1 per coil
};

// The Modbus exception codes a served unit answers with.
constexpr int kIllegalFunction = 1;
constexpr int kIllegalDataAddress = 2;
constexpr int kIllegalDataValue = 3;
constexpr int kServerDeviceFailure = 4;

// Returned by ServedUnit::refresh for a unit that stays silent (a device that does not
// answer): the request gets no reply at all.
constexpr int kNoReply = -1;

// One instrument behind the server: its tables, brought up to date before each request,
// and what its writes do. The server calls it with its unit mutex held.
class ServedUnit {
public:
    virtual ~ServedUnit() = default;
    virtual RegisterBank &bank() = 0;
    // Refreshes the readable tables. Returns 0, a Modbus exception code, or kNoReply.
    virtual int refresh() = 0;
    // A write inside the bank's tables: stores it and acts on it. Returns 0, a Modbus
    // exception code (the bank is left as it was), or kNoReply.
    virtual int write(const WriteRequest &request) = 0;
};

// Failures the server injects into its replies (starbench-simd --fault).
struct ServerFaults {
    int delay_ms = 0;        // every reply waits this long
    int exception_code = 0;  // every request is answered with this exception (1..11; 0: off)
    int drop_after = 0;      // each connection is closed after this many requests (0: never)
    bool corrupt = false;    // replies carry a wrong transaction identifier
    std::string describe() const;  // "delay-ms=0 exception=0 drop-after=0 corrupt=0"
};

// How long a TCP client may keep a connection without using it, and how many may.
struct ServerLimits {
    // A client that has sent nothing for this long (since it connected or its last
    // request was answered) is closed. 0: never.
    std::chrono::milliseconds idle_timeout{60000};
    // A request whose first byte has arrived must be whole within this, and a reply must
    // leave within this; else the connection is closed.
    std::chrono::milliseconds request_timeout{5000};
    // TCP clients at once. One more takes the place of the client idle longest, if one
    // has been idle for kEvictableIdle; else it is closed at once, unanswered.
    int max_connections = 16;
    static constexpr std::chrono::milliseconds kEvictableIdle{1000};
};

// Thrown when the server cannot listen (address in use, not an IPv4 address).
class ServerBindError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A Modbus server for simulated instruments on libmodbus's server API: Modbus TCP on a
// listening socket, and Modbus RTU on serial lines (pseudo-terminals a client opens as
// its serial device). One select() loop over the listening socket, every TCP client and
// every serial line, all non-blocking: each connection's bytes are buffered until they
// make a whole request (request_framing.h), and its reply until the peer takes it, so a
// slow or silent client never holds up another. Each request is dispatched by unit
// identifier to a ServedUnit, refreshed before and applied after, replied by
// modbus_reply from the unit's tables. A serial line drops a partial frame after
// kRtuFrameSilence without a byte, as line noise.
// TCP requests for a unit not served get exception 11 (gateway target failed to
// respond); a serial line answers only its own unit, as a device on a line does.
//
// Threading: run() on one thread; setFaults(), faults() and unitMutex() from any.
class ModbusServer {
public:
    static constexpr std::chrono::milliseconds kRtuFrameSilence{500};

    // Listens on `address` (dotted IPv4) and `port` (0: a free one). Throws
    // ServerBindError naming the address and why, std::invalid_argument for limits that
    // are not positive.
    ModbusServer(const std::string &address, int port, ServerLimits limits = {});
    ~ModbusServer();
    ModbusServer(const ModbusServer &) = delete;
    ModbusServer &operator=(const ModbusServer &) = delete;

    int port() const { return port_; }
    const std::string &address() const { return address_; }
    // Serves `unit` (not owned; it must outlive the server) as unit `unit_id`.
    void addUnit(int unit_id, ServedUnit &unit);
    // Also serves unit `unit_id` (added already) over Modbus RTU on a new pseudo-terminal
    // pair; returns the path a client opens as its serial device ("/dev/pts/4"). Any baud
    // rate and framing the client sets is accepted. Throws ServerBindError when no
    // pseudo-terminal can be had, std::invalid_argument for a unit not served.
    std::string addSerialLine(int unit_id);
    void setFaults(const ServerFaults &faults);
    ServerFaults faults() const;
    const ServerLimits &limits() const { return limits_; }
    // Held while a unit handles a request; take it to change a unit from another thread.
    std::mutex &unitMutex() { return unit_mutex_; }

    // Serves until `should_stop` returns true (checked at least every 50 ms).
    void run(const std::function<bool()> &should_stop);

private:
    struct Connection;
    struct Unit;
    using Clock = std::chrono::steady_clock;
    void accept(Clock::time_point now);
    // Each returns false when the connection is to be closed.
    bool receive(Connection &connection, Clock::time_point now);
    bool answerBuffered(Connection &connection, Clock::time_point now);
    bool flush(Connection &connection, Clock::time_point now);
    bool withinDeadlines(Connection &connection, Clock::time_point now) const;
    // Replies to one whole request into the connection's output.
    void handle(Connection &connection, const std::uint8_t *query, int length, const ServerFaults &faults,
                bool malformed);
    // Runs modbus_reply (or modbus_reply_exception) in `produce` into the connection's
    // output, garbled when `corrupt`.
    void captureReply(Connection &connection, bool corrupt, const std::function<void()> &produce);
    // How long select() may wait: until the next delayed reply is due, at most 50 ms.
    std::chrono::microseconds nextWake(Clock::time_point now) const;

    std::string address_;
    int port_ = 0;
    ServerLimits limits_;
    int capture_fds_[2] = {-1, -1};  // libmodbus writes each reply here, to be queued
    void *ctx_ = nullptr;  // modbus_t
    int listen_fd_ = -1;
    std::map<int, std::unique_ptr<Unit>> units_;
    std::vector<std::unique_ptr<Connection>> connections_;
    std::vector<std::unique_ptr<Connection>> serial_lines_;
    mutable std::mutex faults_mutex_;
    ServerFaults faults_;
    std::mutex unit_mutex_;
};

} // namespace starbench::hal::modbus
