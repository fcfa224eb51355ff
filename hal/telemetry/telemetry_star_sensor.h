#pragma once

// The star sensor under test, heard through its own telemetry (docs/TELEMETRY.md): a
// reader thread takes bytes from the transport, the decoder turns them into frames, and
// each good frame becomes an AttitudeSample stamped on the bench clock (its time tag
// carried over by TagClock, or its arrival when the format has none). nextAttitude()
// returns the first sample whose exposure began after the call (its time less half the
// exposure), so a run never gets an attitude from before it asked. A link that goes quiet, closes or carries only bad frames for
// the timeout ends the wait with a DeviceFault (Unreachable). Such a sensor sends no
// pixels: the capture methods throw DeviceFault; where the format has a star block,
// nextReportedStars() gives the centroids of the next sample, the same wait as
// nextAttitude(), and the runner's star steps use them. Exposure, rate, gain and mode are sent as
// the commands of the description when it has them, and refused otherwise.
//
// Threading: every method may be called from any thread; the reader thread is the
// sensor's own and ends in the destructor.
#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/transport.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace starbench::hal::telemetry {

struct TelemetrySensorConfig {
    FrameDescription description;
    TransportConfig transport;
    std::shared_ptr<Clock> clock;  // the bench clock; required
    std::chrono::milliseconds timeout{2000};  // no good frame for this long: DeviceFault
    // SCHED_FIFO priority (1 .. 99) of the reader thread, so that a loaded workstation does
    // not delay the arrival stamp of a sample without a time tag; 0: the normal scheduler.
    // Needs CAP_SYS_NICE (or root); refused at open with DeviceFault when not granted.
    int realtime_priority = 0;
};

// What the link has seen, for the device panel and the run log.
struct LinkStats {
    std::string link;  // "serial /dev/pts/3 115200 8N1"
    int realtime_priority = 0;  // the reader thread's SCHED_FIFO priority; 0: normal
    DecoderCounters decoder;
    std::uint64_t samples = 0;
    std::uint64_t bytes_received = 0;
    double first_frame_s = 0.0;  // bench clock
    double last_frame_s = 0.0;
    double rate_hz = 0.0;        // good frames per second over the link's life
    // Frames missing between consecutive samples at the sensor's rate (SensorLinkStatus).
    std::uint64_t frames_dropped = 0;
    // Last byte read -> sample ready, on the bench clock (the decoder's own delay).
    double decode_latency_p50_s = 0.0;
    double decode_latency_p99_s = 0.0;
    double decode_latency_max_s = 0.0;
    // Arrival - time tag carried onto the bench clock (transport delay beyond the fastest frame).
    bool time_tagged = false;
    double tag_offset_s = 0.0;   // bench clock - sensor clock
    double tag_latency_p50_s = 0.0;
    double tag_latency_p99_s = 0.0;
    double tag_latency_max_s = 0.0;
    std::string fault;  // empty while the link is up
};

class TelemetryStarSensor : public StarSensor {
public:
    virtual LinkStats linkStats() const = 0;
    // The star centroids of the last sample nextAttitude() or nextReportedStars() returned
    // (empty when the format has no star block).
    virtual std::vector<DecodedStar> lastStars() const = 0;
    // Sends the description's "mode" command with a named value ("track") or "reset".
    virtual void setMode(const std::string &mode_name) = 0;
    virtual void reset() = 0;
};

// "udp 127.0.0.1:1504: 50 good frames, 0 bad (check 0, length 0, cut short 0, layout 0,
// value 0), 0 bytes skipped, 5.00 Hz; decode p99 0.02 ms; time tags: latency p50 0.08 ms,
// p99 0.31 ms, max 0.9 ms" (the last part without time tags, the fault when there is one).
std::string describeLinkStats(const LinkStats &stats);

// Opens the transport and starts reading; throws DeviceFault when the link cannot be opened.
std::unique_ptr<TelemetryStarSensor> openTelemetrySensor(TelemetrySensorConfig config);

} // namespace starbench::hal::telemetry
