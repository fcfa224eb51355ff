// Frame descriptions: the shipped ones read, and a bad one is refused naming its field.
#include "hal/telemetry/frame_description.h"
#include "telemetry_fixture.h"

#include "support/expect_field_error.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace starbench::hal::telemetry {
namespace {

using testing_support::simdDescription;

std::string refusal(const std::string &json)
{
    try {
        parseFrameDescription(json, "sensor.json");
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(accepted)";
}

// The minimal good description with `body` spliced into the top-level object.
std::string minimal(const std::string &fields, const std::string &extra = {})
{
    return R"({"schema": "starbench.telemetry", "version": 1, "name": "t",
               "detector": {"width_px": 512, "height_px": 512, "field_of_view_deg": 10},
               "framing": {"sync": "AA 55", "length": 24},
               "check": {"algorithm": "crc16-ccitt-false", "from": 2},
               "fields": )" + fields + R"(,
               "attitude": {"quaternion": "q"})" + extra + "}";
}
const char *kQ = R"([{"name": "q", "at": 2, "type": "quaternion", "element": "i32", "scale": 1e-9}])";

TEST(TelemetryDescription, theShippedSimdFormatReadsAsDocumented)
{
    const FrameDescription d = simdDescription();
    EXPECT_EQ(d.name, "simd-attitude");
    EXPECT_EQ(d.framing.sync, (std::vector<std::uint8_t>{0xEB, 0x90}));
    EXPECT_EQ(d.framing.fixed_length, 64u);
    ASSERT_TRUE(d.check);
    EXPECT_EQ(d.check->spec.name, "crc16-ccitt-false");
    EXPECT_EQ(d.check->from, 2u);
    EXPECT_EQ(d.check->at_from_end, -2);
    ASSERT_TRUE(d.stars);
    EXPECT_EQ(d.stars->max_stars, 4u);
    const Field *mode = d.field("mode");
    ASSERT_TRUE(mode);
    EXPECT_EQ(mode->scalar.bit_count, 2);
    EXPECT_EQ(mode->enumeration.at(2), "track");
    EXPECT_EQ(d.attitude.counter, "ticks");
    EXPECT_DOUBLE_EQ(d.attitude.counter_rate_hz, 1e6);
    EXPECT_EQ(d.commands.count("exposure"), 1u);
    EXPECT_FALSE(d.commands.at("exposure").initial);  // the frames report it (exposure_ms)
    EXPECT_DOUBLE_EQ(*d.commands.at("rate").initial, 5.0);
    EXPECT_DOUBLE_EQ(d.attitude.latency_exposures, 0.5);
    EXPECT_TRUE(d.field("exposure_ms"));
    EXPECT_EQ(d.detector.width_px, 2048);
}

TEST(TelemetryDescription, theMinimalDescriptionIsAccepted)
{
    EXPECT_EQ(refusal(minimal(kQ)), "(accepted)");
}

TEST(TelemetryDescription, aBadDescriptionIsRefusedNamingTheField)
{
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "u24"}])")),
              "sensor.json: fields[0].type: expected one of u8, u16, u32, u64, i8, i16, i32, i64, f32, f64, quaternion, "
              "got \"u24\"");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "quaternion", "element": "i32"},
                                  {"name": "t", "at": 20, "type": "u32"}])")),
              "sensor.json: fields[1].at: expected the field's 4 bytes within the 22 bytes before the check of the "
              "shortest frame, got 20");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 0, "type": "quaternion", "element": "i32"}])")),
              "sensor.json: fields[0].at: expected a place after the 2-byte sync word, got 0");
    const std::string bad_check = minimal(kQ);
    std::string text = bad_check;
    text.replace(text.find("crc16-ccitt-false"), 17, "crc16");
    EXPECT_NE(refusal(text).find("sensor.json: check.algorithm: expected one of crc16-ccitt-false"), std::string::npos)
        << refusal(text);
    EXPECT_EQ(refusal(minimal(kQ, R"(, "stars": {"count": "q", "at": 2, "stride": 4, "max": 1, "fields": []})")),
              "sensor.json: stars.count: expected a number field, got \"q\"");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "f32", "enum": {"0": "off"}}])")),
              "sensor.json: fields[0].enum: expected raw integer values with names, on an integer field, got an object");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "u8", "bits": [6, 4]}])")),
              "sensor.json: fields[0].bits: expected bits inside the 8-bit value, got [6, 4]");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "u16"}])")),
              "sensor.json: attitude.quaternion: expected a quaternion field, got \"q\"");
    EXPECT_EQ(refusal(minimal(kQ, R"(, "colour": 1)")),
              "sensor.json: colour: expected one of schema, version, name, byte_order, detector, rate_hz, framing, "
              "check, fields, stars, attitude, commands, got an unknown key");
    EXPECT_EQ(refusal(minimal(kQ, R"(, "commands": {"exposure": {"frame": [{"bytes": "AA"}, {"value": "u16"}]}})")),
              "sensor.json: commands.exposure.range: expected [min, max] with 0 < min <= max, got nothing");
    EXPECT_EQ(refusal(minimal(kQ, R"(, "commands": {"focus": {"frame": [{"bytes": "AA"}]}})")),
              "sensor.json: commands.focus: expected one of mode, exposure, reset, rate, gain, got an unknown key");
    EXPECT_EQ(refusal(minimal(kQ, R"(, "commands": {"reset": {"frame": [{"bytes": "AA"}, {"check": {"algorithm": "crc32", "from": 4}}]}})")),
              "sensor.json: commands.reset.frame[1].check.from: expected a start before this part (1), got 4");
    std::string sync = minimal(kQ);
    sync.replace(sync.find("\"AA 55\""), 7, "\"AZ\"");
    EXPECT_EQ(refusal(sync), "sensor.json: framing.sync: expected hexadecimal bytes such as \"EB 90\", got a string \"AZ\"");
    std::string crc = minimal(kQ);
    crc.replace(crc.find("\"algorithm\": \"crc16-ccitt-false\""), 32, "\"algorithm\": \"crc\", \"width\": 16, \"poly\": \"0x11021\"");
    EXPECT_EQ(refusal(crc), "sensor.json: check.poly: expected a value of 16 bits, got 69665");
}

// The refusal as fields, from core/json's reader: the file, the key's path, what it takes and what it was.
TEST(TelemetryDescription, aRefusalIsAFieldErrorOfTheOneShape)
{
    starbench::testing_support::expectFieldError(
        [] { parseFrameDescription(minimal(kQ, R"(, "byte_order": "middle")"), "st9.json"); },
        {"st9.json", "byte_order", "one of big, little", "\"middle\""});
    EXPECT_EQ(refusal(R"({"schema": "starbench.telemetry", "version": 1, "version": 2})"),
              "sensor.json: version: expected each key once, got a second \"version\" (line 1)");
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 70000, "type": "u8"}])")),
              "sensor.json: fields[0].at: expected a whole number in 0 .. 65535, got 70000");
}

TEST(TelemetryDescription, aLengthFieldFormatKnowsItsShortestAndLongestFrame)
{
    const FrameDescription d = testing_support::peerDescription();
    EXPECT_EQ(d.framing.fixed_length, 0u);
    EXPECT_EQ(d.framing.min_length, 31u);
    EXPECT_EQ(d.framing.max_length, 67u);
    EXPECT_EQ(*d.framing.escape_marker, 0x7D);
    EXPECT_EQ(d.attitude.subseconds, "subseconds");
    EXPECT_FALSE(d.fields[5].scalar_first);
    // A star block that would not fit the longest frame is refused.
    EXPECT_EQ(refusal(minimal(R"([{"name": "q", "at": 2, "type": "quaternion", "element": "i16"},
                                  {"name": "n", "at": 10, "type": "u8"}])",
                              R"(, "stars": {"count": "n", "at": 11, "stride": 4, "max": 3,
                                            "fields": [{"name": "x_px", "at": 0, "type": "u16"},
                                                       {"name": "y_px", "at": 2, "type": "u16"}]})")),
              "sensor.json: stars.at: expected a block of max * stride = 12 bytes after the sync word and before the "
              "check of the longest frame (22 bytes), got 11");
}

} // namespace
} // namespace starbench::hal::telemetry
