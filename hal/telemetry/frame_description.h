#pragma once

// A star sensor's telemetry format as data (docs/TELEMETRY.md): how frames are found in
// a byte stream, where each value sits in a frame, how a frame is checked, and how the
// commands the sensor accepts are built. Read from JSON by parseFrameDescription; the
// decoder (frame_decoder.h) and the command encoder (command_encoder.h) only follow it.
#include "hal/telemetry/checks.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal::telemetry {

enum class ByteOrder { Big, Little };
enum class ScalarType { U8, U16, U32, U64, I8, I16, I32, I64, F32, F64 };
std::size_t scalarSize(ScalarType type);
bool scalarSigned(ScalarType type);
bool scalarFloat(ScalarType type);

// How one number is laid out in bytes and turned into a value: value = raw * scale + offset.
struct Scalar {
    ScalarType type = ScalarType::U8;
    ByteOrder byte_order = ByteOrder::Big;
    double scale = 1.0;
    double offset = 0.0;
    // A bit field: `bit_count` bits from bit `bit_lsb` (0 = least significant) of the raw
    // integer; 0 bits for the whole integer. A signed bit field is sign-extended.
    int bit_lsb = 0;
    int bit_count = 0;
};

// A named value at a fixed place in a frame (`at` bytes from the first byte of the sync word).
struct Field {
    std::string name;
    std::size_t at = 0;
    Scalar scalar;
    std::map<std::int64_t, std::string> enumeration;  // raw value -> name; empty: a plain number
    bool quaternion = false;                          // four scalars in a row
    bool scalar_first = true;                         // quaternion order w,x,y,z (else x,y,z,w)
};

// How a frame is found: the sync word, then a fixed length or a length field, and an
// optional escape rule for the bytes after the sync word.
struct Framing {
    std::vector<std::uint8_t> sync;
    std::size_t fixed_length = 0;  // whole frame in bytes, sync and check included; 0: from the length field
    // The length field (when fixed_length is 0): frame length = value + length_adds.
    std::size_t length_at = 0;
    Scalar length_scalar;
    std::int64_t length_adds = 0;
    std::size_t min_length = 0;
    std::size_t max_length = 0;    // frames longer than this are refused (bounded buffers)
    // Escape: after the sync word a `escape_marker` byte means "the next byte XOR escape_xor".
    std::optional<std::uint8_t> escape_marker;
    std::uint8_t escape_xor = 0;
};

// Where the frame's check sits and what it covers: bytes [from, length + to_from_end).
struct FrameCheck {
    CheckSpec spec;
    std::size_t from = 0;
    std::ptrdiff_t to_from_end = 0;      // <= 0: counted back from the frame's end
    std::ptrdiff_t at_from_end = 0;      // where the check value sits, counted back from the end
    ByteOrder byte_order = ByteOrder::Big;
};

// The repeated star block: `count_field` stars of `stride` bytes from `at`.
struct StarBlock {
    std::string count_field;
    std::size_t at = 0;
    std::size_t stride = 0;
    std::size_t max_stars = 0;
    std::vector<Field> fields;  // `at` relative to the block entry; x_px and y_px required
};

// How a frame becomes an attitude sample.
struct AttitudeMapping {
    std::string quaternion;  // a quaternion field
    std::string star_count;  // optional: a field with the stars used
    // Optional: the sample is valid when this field's value (its enumeration name, or the
    // number as text) is one of `valid_values`.
    std::string valid_field;
    std::vector<std::string> valid_values;
    // Time tag: a counter with its rate (ticks per second, wrapping at its width), or
    // seconds plus subseconds. Neither: the frame's arrival time.
    std::string counter;
    double counter_rate_hz = 0.0;
    std::string seconds;
    std::string subseconds;
    double subseconds_per_second = 0.0;
    // The sensor's least delay from the tagged instant to the frame's last byte arriving:
    // latency_s plus latency_exposures times the exposure (the frame's exposure_ms field,
    // else the commanded exposure); 0.5 for a mid-exposure tag on a frame sent at its end.
    double latency_s = 0.0;
    double latency_exposures = 0.0;
};

// One part of a command frame.
struct CommandPart {
    enum class Kind { Bytes, Parameter, Check } kind = Kind::Bytes;
    std::vector<std::uint8_t> bytes;  // Bytes
    Scalar scalar;                    // Parameter: raw = (value - offset) / scale
    std::map<std::string, std::int64_t> names;  // Parameter: a named value ("track" -> 2)
    FrameCheck check;                 // Check over the parts before it: bytes [from, here)
};
struct Command {
    std::string name;  // "mode", "exposure", "reset", "rate", "gain"
    std::vector<CommandPart> parts;
    double min_value = 0.0;  // the parameter's range (exposure_ms, rate_hz...)
    double max_value = 0.0;
    std::optional<double> initial;  // the value the sensor starts with, when known
    bool has_parameter() const;
};

struct Detector {
    int width_px = 0;
    int height_px = 0;
    double field_of_view_deg = 0.0;
};

struct FrameDescription {
    std::string source;  // where it was read from, for messages
    std::string name;
    Framing framing;
    std::optional<FrameCheck> check;
    std::vector<Field> fields;
    std::optional<StarBlock> stars;
    AttitudeMapping attitude;
    std::map<std::string, Command> commands;
    Detector detector;
    double nominal_rate_hz = 0.0;  // the sensor's own output rate

    const Field *field(const std::string &name) const;
};

// Parses a frame description. Throws std::invalid_argument "SOURCE: key.path: expected
// ..., got ..." naming the first bad field; a description whose fields overlap the sync
// word or the check, or reach past the frame, is refused the same way.
FrameDescription parseFrameDescription(const std::string &json, const std::string &source);
// Reads a file (bounded) and parses it.
FrameDescription loadFrameDescription(const std::string &path);
// The descriptions that come with StarBench (resources/telemetry).
std::vector<std::string> shippedDescriptionNames();
// A shipped description by name, or a file (a name with a '/' or ending in .json; a
// relative path starts at `base_directory` when that is given).
FrameDescription loadNamedDescription(const std::string &name_or_path, const std::string &base_directory = {});

} // namespace starbench::hal::telemetry
