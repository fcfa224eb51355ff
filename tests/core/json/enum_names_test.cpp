#include "core/json/enum_names.h"
#include "core/json/json_reader.h"

#include <gtest/gtest.h>

using namespace starbench::json;

namespace {

enum class Colour { Red, Green, Blue };
constexpr EnumNames<Colour, 3> kColours{{{{Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}}}};

} // namespace

TEST(EnumNames, everyValueRoundTripsThroughItsName)
{
    for (Colour c : kColours.values())
        EXPECT_EQ(kColours.parse(kColours.name(c), "colour"), c);
    EXPECT_EQ(kColours.values().size(), 3u);
}

TEST(EnumNames, anUnknownNameIsRefusedWithTheKnownOnes)
{
    try {
        kColours.parse("mauve", "--colour");
        ADD_FAILURE() << "mauve was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "--colour: expected one of red, green, blue, got \"mauve\"");
    }
    EXPECT_FALSE(kColours.find("Red").has_value());  // names are exact
    EXPECT_THROW(kColours.name(static_cast<Colour>(7)), std::invalid_argument);
}

TEST(EnumNames, theReaderReadsAChoiceByTheTable)
{
    JsonObjectReader r = parseJsonObject(R"({"colour": "green", "other": "teal"})", "paint.json");
    EXPECT_EQ(r.choice("colour", kColours), Colour::Green);
    EXPECT_FALSE(r.optionalChoice("absent", kColours).has_value());
    try {
        r.choice("other", kColours);
        ADD_FAILURE() << "teal was accepted";
    } catch (const JsonFieldError &e) {
        EXPECT_STREQ(e.what(), "paint.json: other: expected one of red, green, blue, got \"teal\"");
    }
}
