#include "core/json/json_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

using namespace starbench::json;

namespace {

// The error of `read`, which must throw one.
JsonFieldError errorOf(const std::function<void()> &read)
{
    try {
        read();
    } catch (const JsonFieldError &e) {
        return e;
    }
    ADD_FAILURE() << "no JsonFieldError thrown";
    return JsonFieldError("", "", "", "");
}

JsonObjectReader reader(const char *json)
{
    return parseJsonObject(json, "lab.json");
}

} // namespace

TEST(JsonReader, errorsHaveOneShapeWithSourcePathExpectedAndGot)
{
    const JsonFieldError e = errorOf([] { reader(R"({"devices": {"turntable": {"port": "x"}}})").object("devices").object("turntable").integer("port", Range::between(1, 65535)); });
    EXPECT_EQ(e.source(), "lab.json");
    EXPECT_EQ(e.path(), "devices.turntable.port");
    EXPECT_EQ(e.expected(), "a whole number in 1 .. 65535");
    EXPECT_EQ(e.got(), "a string \"x\"");
    EXPECT_STREQ(e.what(), "lab.json: devices.turntable.port: expected a whole number in 1 .. 65535, got a string \"x\"");
}

TEST(JsonReader, arrayIndicesAreInThePath)
{
    const JsonFieldError e = errorOf([] {
        JsonObjectReader top = reader(R"({"steps": [{"captures": 3}, {"captures": 2.5}]})");
        const JsonArrayReader steps = top.array("steps");
        for (std::size_t i = 0; i < steps.size(); ++i)
            steps.object(i).integer("captures", Range::atLeast(1));
    });
    EXPECT_STREQ(e.what(), "lab.json: steps[1].captures: expected a whole number at least 1, got 2.5");
    EXPECT_STREQ(errorOf([] { reader(R"({"steps": [1]})").array("steps").object(0); }).what(),
                 "lab.json: steps[0]: expected an object, got a number 1");
}

TEST(JsonReader, requiredFieldsAreRefusedWhenMissingAndOptionalOnesAreNot)
{
    JsonObjectReader r = reader(R"({"a": 1})");
    EXPECT_FALSE(r.optionalNumber("b").has_value());
    EXPECT_FALSE(r.optionalString("c").has_value());
    EXPECT_FALSE(r.optionalObject("d").has_value());
    EXPECT_EQ(r.optionalInteger("a"), 1);
    EXPECT_STREQ(errorOf([&] { r.number("b"); }).what(), "lab.json: b: expected a number, got nothing");
    EXPECT_STREQ(errorOf([&] { r.object("devices", "every bench names its devices"); }).what(),
                 "lab.json: devices: expected an object (every bench names its devices), got nothing");
}

TEST(JsonReader, rangesNameTheirBoundsAndUnit)
{
    JsonObjectReader r = reader(R"({"exposure_ms": 0, "fov_deg": 180, "t_c": -300, "n": 7})");
    EXPECT_STREQ(errorOf([&] { r.number("exposure_ms", Range::above(0, "ms")); }).what(),
                 "lab.json: exposure_ms: expected a number above 0 ms, got 0");
    Range below_180 = Range::between(0, 180, "deg");
    below_180.max_open = true;
    EXPECT_STREQ(errorOf([&] { r.number("fov_deg", below_180); }).what(),
                 "lab.json: fov_deg: expected a number in 0 .. 180 deg (180 excluded), got 180");
    EXPECT_STREQ(errorOf([&] { r.number("t_c", Range::atLeast(-273.15, "degC")); }).what(),
                 "lab.json: t_c: expected a number at least -273.15 degC, got -300");
    EXPECT_EQ(r.integer("n", Range::between(7, 7)), 7);
    EXPECT_DOUBLE_EQ(r.number("fov_deg", Range::between(0, 180, "deg")), 180.0);
}

TEST(JsonReader, typesAreCheckedAndTheValueFoundIsNamed)
{
    JsonObjectReader r = reader(R"({"s": "", "b": 1, "n": null, "a": [], "o": {}, "t": true})");
    EXPECT_STREQ(errorOf([&] { r.string("s", true); }).what(), "lab.json: s: expected a non-empty string, got a string \"\"");
    EXPECT_EQ(r.string("s"), "");
    EXPECT_STREQ(errorOf([&] { r.boolean("b"); }).what(), "lab.json: b: expected true or false, got a number 1");
    EXPECT_STREQ(errorOf([&] { r.number("n"); }).what(), "lab.json: n: expected a number, got null");
    EXPECT_STREQ(errorOf([&] { r.object("a"); }).what(), "lab.json: a: expected an object, got an array");
    EXPECT_STREQ(errorOf([&] { r.array("o"); }).what(), "lab.json: o: expected an array, got an object");
    EXPECT_STREQ(errorOf([&] { r.string("t"); }).what(), "lab.json: t: expected a string, got true");
    EXPECT_TRUE(r.boolean("t"));
}

TEST(JsonReader, unsignedIntegersTakeDigitStringsOnlyWhenAllowed)
{
    JsonObjectReader r = reader(R"({"seed": "18446744073709551615", "small": 42, "neg": -1})");
    EXPECT_EQ(r.unsignedInteger("seed", true), 18446744073709551615ull);
    EXPECT_EQ(r.unsignedInteger("small"), 42u);
    EXPECT_STREQ(errorOf([&] { r.unsignedInteger("seed"); }).what(),
                 "lab.json: seed: expected a whole number in 0 .. 9007199254740992, got a string "
                 "\"18446744073709551615\"");
    EXPECT_STREQ(errorOf([&] { r.unsignedInteger("neg", true); }).what(),
                 "lab.json: neg: expected a whole number in 0 .. 9007199254740992 or a string of digits, got -1");
}

TEST(JsonReader, unreadAndUnknownKeysAreRefused)
{
    JsonObjectReader r = reader(R"({"profile": "default", "sede": 1})");
    r.string("profile");
    EXPECT_STREQ(errorOf([&] { r.refuseUnread("one of profile, seed, set"); }).what(),
                 "lab.json: sede: expected one of profile, seed, set, got an unknown key");
    EXPECT_STREQ(errorOf([&] { r.refuseUnknown({"profile", "seed"}); }).what(),
                 "lab.json: sede: expected one of profile, seed, got an unknown key");
    r.take("sede");
    r.refuseUnread("unused");  // every key read: nothing to refuse
}

TEST(JsonReader, textThatIsNotAnObjectOrRepeatsAKeyIsRefused)
{
    const JsonFieldError malformed = errorOf([] { reader(R"({"a": )"); });
    EXPECT_EQ(malformed.path(), "");
    EXPECT_EQ(malformed.expected(), "JSON");
    EXPECT_NE(malformed.got().find("at offset"), std::string::npos) << malformed.got();
    EXPECT_STREQ(errorOf([] { reader("[1]"); }).what(),
                 "lab.json: expected a JSON object at the top level, got an array");
    EXPECT_STREQ(errorOf([] { reader("{\"o\": {\"k\": 1,\n \"k\": 2}}"); }).what(),
                 "lab.json: o.k: expected each key once, got a second \"k\" (line 2)");
}

TEST(JsonReader, filesAreReadBoundedAndNamedBySource)
{
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("json_reader_test_" + std::to_string(::getpid()) + ".json");
    {
        std::ofstream(path) << R"({"rate_hz": -5})";
    }
    JsonObjectReader r = readJsonObjectFile(path, "test file", path.filename().string());
    EXPECT_EQ(errorOf([&] { r.number("rate_hz", Range::above(0, "Hz")); }).what(),
              path.filename().string() + ": rate_hz: expected a number above 0 Hz, got -5");
    std::filesystem::remove(path);
    try {
        readJsonObjectFile("/dev/zero", "test file", "zero");
        ADD_FAILURE() << "a character device was read";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("cannot read test file /dev/zero"), std::string::npos) << e.what();
    }
}
