#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace starbench::hal {

// A camera Aravis can see, as discovery reports it.
struct GenicamDeviceInfo {
    std::string id;        // "Aravis-Fake-GV01", "Basler-21234567"
    std::string serial;
    std::string address;   // IP address (GigE Vision) or bus address (USB3 Vision)
    std::string vendor;
    std::string model;
    std::string protocol;  // "GigEVision", "USB3Vision"
};

// The cameras on every interface Aravis knows (a fresh discovery each call).
std::vector<GenicamDeviceInfo> listGenicamDevices();

// A feature's value after a write, with its limits as the device reports them.
struct GenicamFeatureReply {
    std::string feature;
    double requested = 0.0;
    double applied = 0.0;  // read back: the device may round
    double min = 0.0;
    double max = 0.0;
};

// The stream's counters since it started: Aravis's, and what the backend did with the
// buffers it was handed.
struct GenicamStreamCounters {
    std::uint64_t completed = 0;        // complete buffers
    std::uint64_t failures = 0;         // buffers that could not be completed
    std::uint64_t underruns = 0;        // frames lost for want of a free buffer
    std::uint64_t missing_frames = 0;   // frame ids that never arrived
    std::uint64_t missing_packets = 0;
    bool resend_enabled = false;        // the stream asks for lost packets again (the device offers it)
    std::uint64_t resend_requests = 0;  // packets asked for again
    std::uint64_t resent_packets = 0;   // packets that came on a resend
    std::uint64_t skipped = 0;          // buffers handed out incomplete: reported, never read
    std::uint64_t superseded = 0;       // complete frames a newer one replaced before any capture took them
    std::string last_skip_status;       // why the latest skipped buffer was incomplete
};

// One buffer the stream handed out: its status and, when complete, its pixels in the
// camera's ADU (genicam_pixels.h).
struct GenicamImage {
    bool complete = false;
    std::string status;          // "success", "missing packets", "timeout", ...
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    std::string pixel_format;
    std::vector<std::uint16_t> pixels;
    std::uint64_t device_timestamp_ns = 0;  // 0 when the device does not stamp
    std::uint64_t frame_id = 0;
    std::uint64_t sequence = 0;   // complete frames the stream has delivered, this one included
    double received_ago_s = 0.0;  // how long before it was handed to the caller the host received it
};

// One camera through Aravis's C API (ArvCamera, ArvStream). No glib or Aravis type leaves
// it. Every refusal throws DeviceFault naming the camera and the feature.
//
// While streaming, a thread of its own takes every buffer from the stream as it completes:
// an incomplete one (ARV_BUFFER_STATUS other than SUCCESS) is counted and handed straight
// back; a complete one becomes the latest frame, and the one it replaces goes back to the
// pool. So the pool is never starved by a capture that comes rarely, and an underrun
// means the host could not keep up. Not thread-safe otherwise: GenicamStarSensor
// serialises every call.
class GenicamDevice {
public:
    // Opens the camera whose id, serial number or address is `device` (an address that
    // discovery missed is tried directly). Throws DeviceFault (unreachable) when none answers.
    explicit GenicamDevice(const std::string &device);
    ~GenicamDevice();
    GenicamDevice(const GenicamDevice &) = delete;
    GenicamDevice &operator=(const GenicamDevice &) = delete;

    const GenicamDeviceInfo &info() const { return info_; }
    std::string describe() const;  // "genicam Aravis-Fake-GV01 (GigEVision 127.0.0.1)"

    bool hasFeature(const std::string &feature) const;  // implemented and available now
    // The first of `candidates` the device has; nullopt when none.
    std::optional<std::string> firstFeature(std::initializer_list<const char *> candidates) const;
    double floatValue(const std::string &feature) const;   // Float features
    std::int64_t integerValue(const std::string &feature) const;
    std::string enumValue(const std::string &feature) const;
    std::vector<std::string> enumEntries(const std::string &feature) const;  // available now
    // The device's limits of a Float or Integer feature now (they move with other settings).
    std::pair<double, double> numberLimits(const std::string &feature) const;
    // Writes a Float (or Integer, rounded) feature inside its limits and reads it back.
    // A value outside the limits is refused before it is sent.
    GenicamFeatureReply setNumber(const std::string &feature, double value);
    void setEnum(const std::string &feature, const std::string &value);
    void execute(const std::string &command);

    // Creates the stream with `buffer_count` buffers of PayloadSize and starts acquisition.
    void startStream(int buffer_count);
    void stopStream();
    bool streaming() const;
    // The latest complete frame whose sequence is above `after_sequence`, waiting up to
    // `timeout` for one; nullopt when none came (or the device was lost meanwhile).
    std::optional<GenicamImage> nextImage(std::uint64_t after_sequence, std::chrono::microseconds timeout);
    std::uint64_t lastSequence() const;  // of the latest complete frame; 0 before any
    GenicamStreamCounters counters() const;

    // The control channel was lost (heartbeat failed) or the device stopped answering.
    bool lost() const;
    // Reads a register to learn whether the device still answers; false (and lost()
    // from then on) when it does not.
    bool probe();

private:
    struct Handles;
    void drain();  // the stream thread's loop
    std::unique_ptr<Handles> h_;
    GenicamDeviceInfo info_;
};

} // namespace starbench::hal
