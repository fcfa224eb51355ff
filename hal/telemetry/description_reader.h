#pragma once

// The parts of a frame description, read with core/json's strict reader (a field, its
// scalar, a check, hexadecimal bytes); description_parse.cpp reads the whole and checks
// the layout. Every error is a json::JsonFieldError naming the key's full path.
#include "hal/telemetry/frame_description.h"

#include "core/json/json_reader.h"

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace starbench::hal::telemetry::description {

using json::JsonObjectReader;

// "EB 90", "eb90", "0xEB90": hexadecimal bytes (required).
std::vector<std::uint8_t> bytes(JsonObjectReader &r, std::string_view key);
// "byte_order": "big" or "little", else `fallback`.
ByteOrder byteOrder(JsonObjectReader &r, ByteOrder fallback);
// One of u8 .. f64 (never "quaternion").
ScalarType scalarType(JsonObjectReader &r, std::string_view key);
// type, byte_order, scale, offset, bits: the parts of a Scalar.
Scalar scalar(JsonObjectReader &r, ScalarType type, ByteOrder default_order);
// One field of "fields" or "stars.fields"; `names` are the names taken before it.
Field field(JsonObjectReader r, std::set<std::string> &names, ByteOrder default_order);
// A frame's "check", or a command part's (no "to" or "at": the check follows the bytes).
FrameCheck frameCheck(JsonObjectReader r, bool in_command, ByteOrder default_order);

} // namespace starbench::hal::telemetry::description
