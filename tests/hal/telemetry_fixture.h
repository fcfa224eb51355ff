#pragma once

// Helpers of the telemetry tests: the descriptions they use, frames in them, and a
// virtual null-modem cable (two pseudo-terminals whose masters a thread joins), so both
// ends are real serial ports a peer opens by name.
#include "hal/modbus/pseudo_terminal.h"
#include "hal/telemetry/frame_description.h"
#include "hal/telemetry/frame_encoder.h"

#include <atomic>
#include <cmath>
#include <poll.h>
#include <string>
#include <thread>
#include <unistd.h>

namespace starbench::hal::telemetry::testing_support {

inline FrameDescription simdDescription() { return loadNamedDescription("simd-attitude"); }
inline FrameDescription peerDescription()
{
    return loadFrameDescription(std::string(STARBENCH_TELEMETRY_DATA_DIR) + "/peer-format.json");
}

// The quaternion of a rotation by `angle_rad` about the unit axis (x, y, z).
inline std::array<double, 4> axisAngle(double x, double y, double z, double angle_rad)
{
    const double n = std::sqrt(x * x + y * y + z * z);
    const double s = std::sin(angle_rad / 2) / n;
    return {std::cos(angle_rad / 2), x * s, y * s, z * s};
}

// One frame of the simd-attitude format: frame `k`, tagged `tag_s` (k * 0.2 s unless given)
// on its 1 MHz counter.
inline FrameContent simdContent(int k, int stars = 3, double tag_s = -1.0)
{
    if (tag_s < 0)
        tag_s = 0.2 * k;
    FrameContent c;
    c.q_wxyz = axisAngle(0.3, -0.5, 0.8, 0.01 * k);
    c.values = {{"frame_type", 1}, {"mode", 2}, {"ticks", std::nearbyint(tag_s * 1e6)}, {"stars_used", stars}, {"temperature_c", 21.5},
                {"exposure_ms", 5.0}};  // within the tests' 10 ms frame period
    for (int s = 0; s < stars; ++s)
        c.stars.push_back({{"x_px", 100.25 + 10 * s + k}, {"y_px", 2000.5 - 7 * s}});
    return c;
}

// Two pseudo-terminals joined at their masters: what is written to one end's device is
// read from the other's.
class NullModem {
public:
    NullModem() : a_(modbus::openPseudoTerminal()), b_(modbus::openPseudoTerminal())
    {
        relay_ = std::thread([this] { run(); });
    }
    ~NullModem()
    {
        stop_ = true;
        relay_.join();
        modbus::closePseudoTerminal(a_);
        modbus::closePseudoTerminal(b_);
    }
    const std::string &endA() const { return a_.device; }
    const std::string &endB() const { return b_.device; }

private:
    void run()
    {
        char buffer[4096];
        while (!stop_) {
            pollfd p[2] = {{a_.master_fd, POLLIN, 0}, {b_.master_fd, POLLIN, 0}};
            if (::poll(p, 2, 20) <= 0)
                continue;
            for (int i = 0; i < 2; ++i) {
                if (!(p[i].revents & POLLIN))
                    continue;
                const ssize_t n = ::read(p[i].fd, buffer, sizeof buffer);
                for (ssize_t done = 0; n > 0 && done < n;) {
                    const ssize_t w = ::write(p[1 - i].fd, buffer + done, static_cast<std::size_t>(n - done));
                    if (w <= 0)
                        break;
                    done += w;
                }
            }
        }
    }
    modbus::PseudoTerminal a_;
    modbus::PseudoTerminal b_;
    std::atomic<bool> stop_{false};
    std::thread relay_;
};

} // namespace starbench::hal::telemetry::testing_support
