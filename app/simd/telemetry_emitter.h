#pragma once

#include "hal/sim/sim_world.h"
#include "hal/telemetry/frame_description.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace starbench::simd {

// starbench-simd's star sensor as a real one talks: each output of the world's attitude
// stream becomes a telemetry frame of `description` (docs/TELEMETRY.md), written to a
// pseudo-terminal and/or sent as a UDP datagram, and the commands of the description that
// come back on either (exposure, rate, mode, reset) act on the world. What a frame
// carries: the attitude quaternion, the stars used (attitude.star_count), validity (a
// value of attitude.valid.in, or one outside it), the time tag (the mid-exposure time on
// the simd clock as a counter or seconds and subseconds), fields named temperature_c and
// exposure_ms, and up to the block's max star centroids (x_px, y_px): the stars the
// simulated sensor tracked in that exposure (the pattern's stars its solution used, or,
// with the single star on, that star), which te-single, HSFE and LSFE are measured from.
//
// Threading: two threads of its own, from construction to destruction: one sends the
// frames, one reads and applies the commands as they come. The world comes from `world`
// each time (a reset replaces it).
class TelemetryEmitter {
public:
    using WorldSource = std::function<std::shared_ptr<hal::sim::SimWorld>()>;
    // Throws std::runtime_error when the pty or the socket cannot be had,
    // std::invalid_argument for a bad UDP target.
    TelemetryEmitter(hal::telemetry::FrameDescription description, WorldSource world, bool pty,
                     const std::string &udp_target);
    ~TelemetryEmitter();
    TelemetryEmitter(const TelemetryEmitter &) = delete;
    TelemetryEmitter &operator=(const TelemetryEmitter &) = delete;

    const std::string &ptyDevice() const { return pty_device_; }  // empty without a pty
    const std::string &udpTarget() const { return udp_target_; }

private:
    void run();
    void send(const std::vector<std::uint8_t> &frame);
    void readCommands();  // the command thread
    void apply(const std::string &name, double value, const std::string &named);

    hal::telemetry::FrameDescription d_;
    WorldSource world_;
    int pty_master_ = -1;
    int pty_slave_ = -1;
    std::string pty_device_;
    int udp_ = -1;
    std::string udp_target_;
    std::vector<std::uint8_t> command_bytes_;
    std::atomic<bool> stop_{false};
    std::atomic<bool> standby_{false};
    std::thread thread_;
    std::thread commands_;
};

} // namespace starbench::simd
