#pragma once

#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/remote/sensor_protocol.h"
#include "hal/remote/socket_io.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace starbench::hal::remote {

struct RemoteSensorConfig {
    std::string host = "127.0.0.1";
    int port = 1503;
    std::chrono::milliseconds connect_timeout{2000};
    // How long a reply may take beyond the operation itself: a capture may take its
    // exposure longer, nextAttitude one attitude period and an exposure longer.
    std::chrono::milliseconds response_timeout{2000};
    // The bench clock. When given, frame and attitude timestamps are carried over from
    // the sensor's clock to it (by the sensor's clock reading in each reply, taken when
    // the reply's header arrives); else they stay on the sensor's clock.
    std::shared_ptr<Clock> clock;
};

// The star sensor served over the star-sensor protocol (docs/SENSOR_PROTOCOL.md) by
// starbench-simd, or anything else that speaks it. One TCP connection, opened when
// constructed; a lost link (closed, reset, no reply in time, a reply that breaks the
// protocol) is closed and the next call connects again. Every failure is a DeviceFault
// whose text starts with "star sensor at HOST:PORT: ", e.g. "... no reply within 2000 ms";
// the sensor's own refusals (out-of-range exposure, dropped frame) carry its text.
//
// Threading: every method from any thread; calls are serialised, one request in flight.
class RemoteStarSensor final : public StarSensor {
public:
    // Connects and asks for the sensor's exposure and attitude rate (for the reply
    // timeouts). Throws DeviceFault when the sensor cannot be reached or does not speak
    // the protocol; std::invalid_argument for a port outside 1..65535 or a timeout <= 0.
    explicit RemoteStarSensor(RemoteSensorConfig config);
    ~RemoteStarSensor() override = default;

    SensorInfo info() const override;
    void setExposure(double exposure_ms) override;
    double exposureMs() const override;
    void setGain(double gain_e_per_adu) override;
    double gainEPerAdu() const override;
    Frame captureFull() override;
    Frame captureWindow(const PixelWindow &window) override;
    double temperatureC() const override;
    void setAttitudeRate(double rate_hz) override;
    double attitudeRateHz() const override;
    AttitudeSample nextAttitude() override;

    const std::string &where() const { return where_; }  // "star sensor at 127.0.0.1:1503"
    bool connected() const;
    int reconnects() const;  // connections opened after the first

private:
    struct Reply {
        MessageType type;
        std::vector<std::uint8_t> payload;
        double received_s = 0.0;  // the bench clock when the header arrived
    };
    // One round trip: sends the request, returns the reply of type `expected`; an Error
    // reply or a broken link throws DeviceFault. `extra` lengthens the reply timeout.
    Reply call(MessageType request, const std::vector<std::uint8_t> &payload, MessageType expected,
               std::chrono::milliseconds extra = std::chrono::milliseconds(0)) const;
    double number(MessageType request) const;
    void connectLocked() const;
    [[noreturn]] void linkLost(const std::string &why) const;
    std::chrono::milliseconds exposureAllowance() const;
    // A timestamp on the sensor's clock, on the bench clock.
    double onBenchClock(double sensor_s, double sensor_clock_s, const Reply &reply) const;
    // A capture request's Frame reply, its timestamp on the bench clock.
    Frame captured(MessageType type, const std::vector<std::uint8_t> &payload);

    RemoteSensorConfig config_;
    std::string where_;
    mutable std::mutex mutex_;
    mutable Socket socket_;
    mutable std::uint32_t next_request_id_ = 1;
    mutable int connections_ = 0;
    // The last exposure and attitude rate seen, for the reply timeouts.
    mutable double exposure_ms_ = 0.0;
    mutable double attitude_rate_hz_ = 5.0;
};

std::unique_ptr<RemoteStarSensor> makeRemoteStarSensor(const RemoteSensorConfig &config);

} // namespace starbench::hal::remote
