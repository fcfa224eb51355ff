#include "core/plan/json_array_split.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

TEST(JsonArraySplit, DelimitsEachElementAndLeavesAPlaceholder)
{
    const std::string json = R"({"a": {"steps": [9]}, "steps": [ {"x": [1, 2], "s": "],\"{"} ,
        {"y": {"z": [3]}}, 4 ], "b": "steps"})";
    const auto split = splitTopLevelArray(json, "steps");
    ASSERT_TRUE(split);
    ASSERT_EQ(split->elements.size(), 3u);
    EXPECT_EQ(split->elements[0], R"({"x": [1, 2], "s": "],\"{"})");
    EXPECT_EQ(split->elements[1], R"({"y": {"z": [3]}})");
    EXPECT_EQ(split->elements[2], "4");
    // Only the top-level member is split; the nested "steps" and the string "steps" stay.
    EXPECT_EQ(split->rest, R"({"a": {"steps": [9]}, "steps": [], "b": "steps"})");
}

TEST(JsonArraySplit, AnEmptyArrayHasNoElements)
{
    const auto split = splitTopLevelArray(R"({"steps": [ ], "n": 1})", "steps");
    ASSERT_TRUE(split);
    EXPECT_TRUE(split->elements.empty());
    EXPECT_EQ(split->rest, R"({"steps": [], "n": 1})");
}

TEST(JsonArraySplit, EmptyElementsAreKeptForTheirOwnParseToRefuse)
{
    const auto split = splitTopLevelArray(R"({"steps": [{}, , {}, ]})", "steps");
    ASSERT_TRUE(split);
    ASSERT_EQ(split->elements.size(), 4u);
    EXPECT_TRUE(split->elements[1].empty());
    EXPECT_TRUE(split->elements[3].empty());
}

TEST(JsonArraySplit, TextItCannotDelimitIsLeftToTheWholeParse)
{
    EXPECT_FALSE(splitTopLevelArray(R"({"other": [1]})", "steps"));          // no such member
    EXPECT_FALSE(splitTopLevelArray(R"({"steps": {"a": 1}})", "steps"));     // not an array
    EXPECT_FALSE(splitTopLevelArray(R"({"steps": [1, 2})", "steps"));        // unbalanced
    EXPECT_FALSE(splitTopLevelArray(R"({"steps": [1, "2]})", "steps"));      // unterminated string
    EXPECT_FALSE(splitTopLevelArray(R"([{"steps": [1]}])", "steps"));        // not an object at the top
    EXPECT_FALSE(splitTopLevelArray(R"({"steps": [1]}})", "steps"));         // a bracket too many
    EXPECT_FALSE(splitTopLevelArray("", "steps"));
}

} // namespace
} // namespace starbench
