#pragma once

// The streaming frame decoder: bytes in, in whatever pieces the transport delivers them;
// whole, checked frames out. A frame is handed on only when it is complete, its length is
// in range, its check matches and its star block fits, so a sample is never built from
// part of a frame. A bad frame is counted by its reason and skipped; the search for the
// next sync word starts again at the byte after the bad frame's sync word, so a frame
// that was cut short does not take the next good one with it. Memory is bounded by the
// description's longest frame.
//
// Threading: one decoder per stream, used by one thread at a time.
#include "hal/telemetry/frame_description.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace starbench::hal::telemetry {

struct DecodedStar {
    double x_px = 0.0;
    double y_px = 0.0;
    std::vector<double> values;  // every star field, in the description's order
};

// One good frame, read by the description. Reused between frames (no allocation per frame
// once warm).
struct DecodedFrame {
    std::vector<double> values;               // per description field (quaternion fields: NaN)
    std::vector<std::int64_t> raw;            // the raw integer of each integer field
    std::array<double, 4> q_wxyz = {1, 0, 0, 0};  // the attitude quaternion, normalised
    double q_norm = 1.0;                      // its norm as sent
    bool valid = true;                        // by attitude.valid (true when not described)
    int star_count = 0;                       // by attitude.star_count, else the star block's count
    std::vector<DecodedStar> stars;
    bool has_time_tag = false;
    double tag_s = 0.0;       // the time tag in seconds (a counter: ticks / rate, before unwrapping)
    double tag_wrap_s = 0.0;  // a counter's wrap period in seconds; 0: does not wrap
    std::size_t length = 0;   // frame bytes after unescaping
};

struct DecoderCounters {
    std::uint64_t frames_good = 0;
    std::uint64_t frames_bad = 0;  // the sum of the reasons below
    std::uint64_t bad_check = 0;      // the check did not match
    std::uint64_t bad_length = 0;     // the length field out of range
    std::uint64_t bad_truncated = 0;  // a sync word came before the frame was whole (escaped formats)
    std::uint64_t bad_layout = 0;     // a star count beyond the block or the frame
    std::uint64_t bad_value = 0;      // a quaternion far from unit norm, a NaN
    std::uint64_t bytes_skipped = 0;  // bytes outside any good frame
};

class FrameDecoder {
public:
    using Sink = std::function<void(const DecodedFrame &)>;
    explicit FrameDecoder(FrameDescription description);

    // Feeds bytes; calls `sink` for every good frame completed by them, in order.
    void feed(const std::uint8_t *data, std::size_t size, const Sink &sink);
    const DecoderCounters &counters() const { return counters_; }
    const FrameDescription &description() const { return d_; }
    // Forgets a frame in progress (after a reconnection); its bytes count as skipped.
    void reset();

private:
    enum class Bad { Check, Length, Truncated, Layout, Value };
    void byte(std::uint8_t b, const Sink &sink);
    void beginFrame();
    void complete(const Sink &sink);
    void reject(Bad why, const Sink &sink);
    bool decodeFields();
    std::size_t syncAdvance(std::size_t matched, std::uint8_t b) const;

    FrameDescription d_;
    std::optional<Checker> checker_;
    DecoderCounters counters_;
    std::size_t sync_matched_ = 0;  // sync bytes matched while hunting (or, escaped, inside a frame)
    bool in_frame_ = false;
    bool escape_pending_ = false;
    std::size_t expected_length_ = 0;  // 0: not known yet
    std::vector<std::uint8_t> frame_;  // unescaped bytes of the frame in progress, sync included
    std::vector<std::uint8_t> raw_;    // the same bytes as received, for a rescan after a bad frame
    std::vector<std::uint8_t> rescan_;
    DecodedFrame out_;
    int quaternion_field_ = -1;
    int valid_field_ = -1;
    int count_field_ = -1;
    int stars_count_field_ = -1;
    int counter_field_ = -1;
    int seconds_field_ = -1;
    int subseconds_field_ = -1;
    std::vector<std::int64_t> valid_raw_;  // attitude.valid's values as raw integers
};

// Reads one scalar from `p` (its size by type) as raw integer (bit field applied, sign
// extended) and as value (raw * scale + offset). Exposed for the command encoder's tests.
double readScalar(const Scalar &s, const std::uint8_t *p, std::int64_t *raw_out);
// Writes `raw` (or, for a floating type, `value`) in the scalar's type and byte order.
void writeScalar(const Scalar &s, std::int64_t raw, double value, std::uint8_t *p);

} // namespace starbench::hal::telemetry
