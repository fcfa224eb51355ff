#include "hal/files/json_duplicate_keys.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace starbench::files {
namespace {

TEST(JsonDuplicateKeys, aRepeatedTopLevelKeyIsFoundWithItsLine)
{
    const auto found = findDuplicateJsonKey("{\n  \"seed\": 1,\n  \"name\": \"x\",\n  \"seed\": 2\n}\n");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->key, "seed");
    EXPECT_EQ(found->object, "");
    EXPECT_EQ(found->line, 4u);
}

TEST(JsonDuplicateKeys, aNestedObjectIsNamedByItsPath)
{
    const auto found = findDuplicateJsonKey(
        R"({"devices": {"turntable": {"backend": "sim", "backend": "modbus-tcp"}}})");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->key, "backend");
    EXPECT_EQ(found->object, "devices.turntable");
}

TEST(JsonDuplicateKeys, objectsInArraysAreNamedByTheirIndex)
{
    const auto found = findDuplicateJsonKey(
        R"({"frames": [{"file": "a.fits", "timestamp_s": 0}, {"file": "b.fits", "file": "c.fits"}]})");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->key, "file");
    EXPECT_EQ(found->object, "frames[1]");
}

TEST(JsonDuplicateKeys, escapesAreResolvedBeforeComparing)
{
    const auto found = findDuplicateJsonKey(R"({"gain": 1, "g\u0061in": 2})");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->key, "gain");
}

TEST(JsonDuplicateKeys, theSameKeyInDifferentObjectsAndValuesLikeKeysAreFine)
{
    EXPECT_FALSE(findDuplicateJsonKey(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})"));
    EXPECT_FALSE(findDuplicateJsonKey(R"({"a": "a", "b": ["a", "a"], "c": "{\"c\": 1, \"c\": 2}"})"));
    EXPECT_FALSE(findDuplicateJsonKey(R"({"a\"b": 1, "a": 2, "b": 3})"));
    EXPECT_FALSE(findDuplicateJsonKey("[1, 2, {\"k\": [3, {\"k\": 4}]}]"));
}

TEST(JsonDuplicateKeys, aKeyAfterANestedValueIsStillCompared)
{
    const auto found = findDuplicateJsonKey(R"({"sim": {"seed": 1}, "list": [1, {"q": 2}], "sim": 3})");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->key, "sim");
    EXPECT_EQ(found->object, "");
}

TEST(JsonDuplicateKeys, textThatIsNotJsonEndsTheWalkQuietly)
{
    EXPECT_FALSE(findDuplicateJsonKey("{\"a\": \"unterminated"));
    EXPECT_FALSE(findDuplicateJsonKey("}}]]"));
    EXPECT_FALSE(findDuplicateJsonKey(std::string(5000, '[')));
}

TEST(JsonDuplicateKeys, rejectNamesTheKeyTheObjectAndTheSource)
{
    try {
        rejectDuplicateJsonKeys("{\"optics\": {\"f_mm\": 50,\n \"f_mm\": 60}}", "lab.json");
        FAIL() << "no error";
    } catch (const std::invalid_argument &e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("lab.json: duplicate key \"f_mm\" in \"optics\" (line 2)"), std::string::npos)
            << message;
    }
    EXPECT_NO_THROW(rejectDuplicateJsonKeys(R"({"a": 1})", "ok.json"));
}

} // namespace
} // namespace starbench::files
