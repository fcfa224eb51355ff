// The list parameters as `--param`, the planner and the wizards read them: each entry
// checked, a bad one named by its position and text.
#include "core/plan/parameter_lists.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

TEST(ParameterLists, readsNumbersWithBlanksAndExponents)
{
    EXPECT_EQ(parseNumberList("0.05, 1 ,5e0", "rate.rates_deg_s"), (std::vector<double>{0.05, 1.0, 5.0}));
    EXPECT_EQ(parseNumberList("-20", "thermal.setpoints_c"), (std::vector<double>{-20.0}));
}

TEST(ParameterLists, aBadNumberIsNamedByItsEntry)
{
    try {
        parseNumberList("0.5, fast, 2", "rate.rates_deg_s");
        FAIL() << "\"fast\" was read as a number";
    } catch (const ListEntryError &e) {
        EXPECT_EQ(e.entry(), 2u);
        EXPECT_EQ(e.count(), 3u);
        EXPECT_EQ(e.text(), "fast");
        EXPECT_EQ(e.expected(), "a number");
        EXPECT_STREQ(e.what(), "plan parameter rate.rates_deg_s: entry 2 of 3, \"fast\", is not a number");
    }
    // An empty entry (a doubled comma, a trailing one) is not a number either.
    EXPECT_THROW(parseNumberList("1,,2", "rate.rates_deg_s"), ListEntryError);
    EXPECT_THROW(parseNumberList("1,2,", "rate.rates_deg_s"), ListEntryError);
    EXPECT_THROW(parseNumberList("", "rate.rates_deg_s"), ListEntryError);
}

TEST(ParameterLists, readsAxesByName)
{
    EXPECT_EQ(parseRateAxisList("tilt, azimuth", "rate.axes"), (std::vector<RateAxis>{RateAxis::Tilt, RateAxis::Azimuth}));
    try {
        parseRateAxisList("azimuth,roll", "rate.axes");
        FAIL() << "\"roll\" was read as an axis";
    } catch (const ListEntryError &e) {
        EXPECT_EQ(e.entry(), 2u);
        EXPECT_STREQ(e.what(), "plan parameter rate.axes: entry 2 of 2, \"roll\", is not one of azimuth, tilt, both");
    }
}

TEST(ParameterLists, textsReadBackAsTheSameLists)
{
    const std::vector<double> rates{0.05, 1.0 / 3.0, 5.0};
    EXPECT_EQ(parseNumberList(numberListText(rates), "rate.rates_deg_s"), rates);
    EXPECT_EQ(numberListText({0.05, 2.0}, ", "), "0.05, 2");
    const std::vector<RateAxis> axes{RateAxis::Both, RateAxis::Azimuth};
    EXPECT_EQ(rateAxisListText(axes), "both,azimuth");
    EXPECT_EQ(parseRateAxisList(rateAxisListText(axes), "rate.axes"), axes);
}

} // namespace
} // namespace starbench
