#pragma once

// Aravis's GigE Vision fake camera on 127.0.0.1 for the genicam backend's tests: the stock
// arv-fake-gv-camera-0.8 process, or an ArvGvFakeCamera in this process whose frames show
// a star rendered by the simulator's spot renderer. Only one fake can hold the GVCP port
// on 127.0.0.1 at a time: the tests share the "aravis_loopback" resource lock.
#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/camera/genicam_config.h"
#include "hal/sim/sim_config.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <string>
#include <sys/types.h>

namespace starbench::test {

// The wall clock, as a real bench has it.
class WallClock final : public hal::Clock {
public:
    double nowS() const override
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void sleepFor(double duration_s) override
    {
        if (duration_s > 0.0)
            std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// A serial number this test program's fake camera answers to.
std::string fakeSerial(const std::string &tag);

// Waits (bounded) until discovery sees a camera with that serial; false if it never does.
bool waitForCamera(const std::string &serial, double timeout_s);

// The stock fake camera process, started by the constructor and killed by kill() or the
// destructor. Throws std::runtime_error when it cannot be started or is not seen.
class FakeCameraProcess {
public:
    explicit FakeCameraProcess(std::string serial, double lost_packets_per_thousand = 0.0);
    ~FakeCameraProcess();
    FakeCameraProcess(const FakeCameraProcess &) = delete;
    FakeCameraProcess &operator=(const FakeCameraProcess &) = delete;

    const std::string &serial() const { return serial_; }
    void kill();  // SIGKILL: the camera disappears at once

private:
    std::string serial_;
    pid_t pid_ = -1;
};

// A star on the in-process fake camera, in sensor pixels, and its brightness.
struct FakeStar {
    double x_px = 0.0;
    double y_px = 0.0;
    double photons_per_s = 2.0e6;
};

// What the in-process fake camera offers beyond Aravis's stock fake.
struct StarFakeOptions {
    // Routes TriggerSource Line0 to the fake's trigger register, which pulseLine0() (or a
    // pulse train) sets: Aravis 0.8.26's fake sends no frame for a Line0 source of its own.
    // The Software source is then unusable on that camera.
    bool line0_pulsed_by_test = false;
    // Writes the GVCP capability register's packet-resend bit before any client connects,
    // so the client's stream asks for lost packets again. The fake does not answer those
    // requests: the capability is advertised by the test, not implemented.
    bool advertise_packet_resend = false;
};

// An ArvGvFakeCamera on 127.0.0.1 in this process whose fill pattern renders `star` with
// hal::sim::SpotRenderer (background, shot and read noise, PSF) in Mono8, Mono12, Mono12p
// or Mono16. Its GenICam XML is the stock one with Mono12 and Mono12p added to PixelFormat.
class StarFakeCamera {
public:
    StarFakeCamera(std::string serial, FakeStar star, hal::sim::DetectorConfig detector = {},
                   hal::sim::SpotConfig spot = {}, StarFakeOptions options = {});
    ~StarFakeCamera();
    StarFakeCamera(const StarFakeCamera &) = delete;
    StarFakeCamera &operator=(const StarFakeCamera &) = delete;

    const std::string &serial() const { return serial_; }
    const FakeStar &star() const;
    void setStar(FakeStar star);                // takes effect from the next frame
    void setLostPacketRatio(double ratio);      // gvsp-lost-ratio, 0 .. 1
    std::uint64_t framesRendered() const;
    // How often the fake looks at its trigger in trigger mode (the stock default is 25 Hz).
    void setTriggerFrequency(double frequency_hz);
    // Writes a register of the fake's memory (big endian, as GVCP reads it).
    void writeRegister(std::uint32_t address, std::uint32_t value);
    // An edge on Line0 (line0_pulsed_by_test): the fake starts one frame at its next look.
    void pulseLine0();
    // A pulse train on Line0 at `rate_hz` from a thread of its own until stopPulses().
    void startPulses(double rate_hz);
    void stopPulses();
    std::uint64_t pulsesSent() const;

    struct State;

private:
    std::string serial_;
    std::unique_ptr<State> state_;
};

// The conversion gain the tests give the fake cameras: 4 / GainRaw e-/ADU (4 at GainRaw
// 1, a linear scale). The in-process star fake renders with it.
hal::GenicamConversionGain fakeConversionGain();
// The stock fake's settings for the tests: 512 x 512 Mono16 at 50 Hz, 10 ms, GainRaw 4
// (1 e-/ADU).
hal::GenicamConfig stockFakeConfig(const std::string &serial);
// The star fake's settings for the tests: 256 x 256 Mono16 at 40 Hz, 10 ms, gain 4 (1 e-/ADU).
hal::GenicamConfig starFakeConfig(const std::string &serial);
// The stock pattern is a ramp along the anti-diagonals: every pixel equals its upper
// right neighbour. A buffer with packets missing or left from an older frame breaks it.
bool isWholeRamp(const hal::Frame &frame);

// The fake camera's path (aravis-tools), from the build.
std::string fakeCameraExecutable();

} // namespace starbench::test
