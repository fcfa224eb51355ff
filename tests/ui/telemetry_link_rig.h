#pragma once

// A star sensor heard through its telemetry on a pseudo-terminal, for the UI tests: the
// test writes good frames (simd-attitude, tagged 0.2 s apart at its 5 Hz), frames whose
// check fails, and gaps (frames never sent), and the panel or the bench check reads the
// link's counters.
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/pseudo_terminal.h"
#include "hal/telemetry/frame_description.h"
#include "hal/telemetry/frame_encoder.h"
#include "hal/telemetry/telemetry_star_sensor.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <unistd.h>
#include <vector>

namespace starbench::testing_support {

class TelemetryLinkRig {
public:
    TelemetryLinkRig() : pty_(hal::modbus::openPseudoTerminal()), description_(hal::telemetry::loadNamedDescription("simd-attitude")) {}
    ~TelemetryLinkRig() { hal::modbus::closePseudoTerminal(pty_); }

    // A sensor on this rig's line (the bench takes it).
    std::unique_ptr<hal::telemetry::TelemetryStarSensor> openSensor(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000))
    {
        hal::telemetry::TelemetrySensorConfig c;
        c.description = description_;
        c.transport.kind = hal::telemetry::TransportConfig::Kind::Serial;
        c.transport.device = pty_.device;
        c.transport.baud = 921600;
        c.clock = hal::modbus::makeRealTimeClock();
        c.timeout = timeout;
        return hal::telemetry::openTelemetrySensor(std::move(c));
    }

    // Frame number `k`, tagged 0.2 s * k on the sensor's clock unless `tag_s` is given; `bad`: its check fails.
    void send(int k, bool bad = false, double tag_s = -1.0)
    {
        if (tag_s < 0)
            tag_s = 0.2 * k;
        hal::telemetry::FrameContent c;
        const double angle = 0.01 * k;
        c.q_wxyz = {std::cos(angle / 2), 0.0, 0.0, std::sin(angle / 2)};
        c.values = {{"frame_type", 1}, {"mode", 2}, {"ticks", std::nearbyint(tag_s * 1e6)}, {"stars_used", 3},
                    {"temperature_c", 21.5}, {"exposure_ms", 5.0}};
        for (int s = 0; s < 3; ++s)
            c.stars.push_back({{"x_px", 100.25 + 10 * s}, {"y_px", 200.5 - 7 * s}});
        std::vector<std::uint8_t> b = hal::telemetry::encodeFrame(description_, c);
        if (bad)
            b[b.size() / 2] ^= 0x5A;
        std::size_t done = 0;
        while (done < b.size()) {
            const ssize_t n = ::write(pty_.master_fd, b.data() + done, b.size() - done);
            if (n <= 0)
                return;
            done += static_cast<std::size_t>(n);
        }
    }
    void close() { hal::modbus::closePseudoTerminal(pty_); }

private:
    hal::modbus::PseudoTerminal pty_;
    hal::telemetry::FrameDescription description_;
};

} // namespace starbench::testing_support
