#pragma once

#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/remote/socket_io.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace starbench::hal::remote {

// Failures the server injects into the sensor link (starbench-simd --fault sensor-...).
struct SensorLinkFaults {
    int delay_ms = 0;    // every reply waits this long
    int drop_after = 0;  // each connection is closed after this many requests, the next one unanswered (0: never)
    bool any() const { return delay_ms != 0 || drop_after != 0; }
    std::string describe() const;  // "sensor-delay-ms=0 sensor-drop-after=0"
};

// How long a client may keep a connection without using it, and how many may.
struct SensorServerLimits {
    // A client that sends nothing for this long between requests is closed, unanswered.
    // 0: never.
    std::chrono::milliseconds idle_timeout{60000};
    // A message whose first byte has arrived must be whole within this (else an Error
    // reply and the connection is closed), and a reply must leave within this.
    std::chrono::milliseconds request_timeout{5000};
    // Clients at once. One more takes the place of the client idle longest, if one has
    // been idle for kEvictableIdle; else it gets an Error reply ("too many clients") and
    // is closed.
    int max_connections = 16;
    static constexpr std::chrono::milliseconds kEvictableIdle{1000};
};

// Thrown when the server cannot listen (address in use, not an IPv4 address).
class SensorServerBindError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Serves a star sensor over the star-sensor protocol (docs/SENSOR_PROTOCOL.md): one
// thread accepts, one thread per connection reads a request, carries it out on the
// sensor `source` hands out for it, and replies, each wait bounded by `limits`. A message that breaks the framing (bad
// magic, oversized, truncated) gets an Error reply and the connection is closed; a
// version mismatch, an unknown type or a bad payload an Error reply, and it goes on.
//
// Threading: every method from any thread. Requests of different connections run at
// the same time; the sensor serialises them.
class SensorServer {
public:
    // The sensor a request is carried out on, and the clock it stamps its frames on (may be null).
    struct Served {
        std::shared_ptr<StarSensor> sensor;
        std::shared_ptr<Clock> clock;
    };
    using SensorSource = std::function<Served()>;

    // Listens on `address` (dotted IPv4) and `port` (0: a free one). Throws
    // SensorServerBindError naming the address and why, std::invalid_argument for limits
    // that are not positive.
    SensorServer(const std::string &address, int port, SensorSource source, SensorServerLimits limits = {});
    ~SensorServer();  // closes every connection and joins the threads
    SensorServer(const SensorServer &) = delete;
    SensorServer &operator=(const SensorServer &) = delete;

    int port() const { return port_; }
    const std::string &address() const { return address_; }
    void setFaults(const SensorLinkFaults &faults);  // throws std::invalid_argument for negative values
    SensorLinkFaults faults() const;
    int connectionCount() const;
    // Requests read in full and not yet answered: a test waits on it to act mid-request.
    int requestsInProgress() const { return requests_in_progress_.load(); }
    const SensorServerLimits &limits() const { return limits_; }

private:
    // Connection::idle_since while a request is being read or carried out.
    static constexpr SteadyClock::rep kBusy = -1;
    struct Connection {
        Socket socket;
        std::thread thread;
        std::atomic<bool> done{false};
        // Since when the connection has waited for a request (steady-clock ticks), or kBusy.
        std::atomic<SteadyClock::rep> idle_since{kBusy};
    };
    void acceptLoop();
    // At the cap: closes the connection idle longest, if one has been idle long enough.
    bool evictIdlest();
    void serve(Connection &connection);
    bool stopping() const { return stopping_.load(); }
    // Sleeps `ms`, waking early when the server stops.
    void pause(int ms) const;
    // Joins the connections that have ended (all of them when `all`).
    void reap(bool all);

    std::string address_;
    int port_ = 0;
    SensorServerLimits limits_;
    Socket listener_;
    SensorSource source_;
    std::atomic<bool> stopping_{false};
    std::atomic<int> requests_in_progress_{0};
    mutable std::mutex faults_mutex_;
    SensorLinkFaults faults_;
    mutable std::mutex connections_mutex_;
    std::list<std::unique_ptr<Connection>> connections_;
    std::thread acceptor_;
};

} // namespace starbench::hal::remote
