#pragma once

#include "core/plan/plan.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace starbench {

// An entry of a list parameter that is not one: which (from 1), of how many, as typed
// (blanks trimmed), and what it should have been ("a number", "one of azimuth, tilt, both"),
// for a message in the reader's own language.
class ListEntryError : public std::invalid_argument {
public:
    ListEntryError(const std::string &parameter, std::size_t entry, std::size_t count, std::string text,
                   std::string expected);
    std::size_t entry() const { return entry_; }
    std::size_t count() const { return count_; }
    const std::string &text() const { return text_; }
    const std::string &expected() const { return expected_; }

private:
    std::size_t entry_;
    std::size_t count_;
    std::string text_;
    std::string expected_;
};

// The list parameters as typed, on the command line (`--param rate.rates_deg_s=0.1,1,5`)
// and in the planner and wizards alike: entries separated by commas, blanks around an
// entry ignored. Both throw ListEntryError naming the parameter and the entry that is not
// one: "plan parameter rate.rates_deg_s: entry 2 of 3, "x", is not a number". Limits (rates in (0, 360] deg/s, each axis once) are
// validatePlanParameters'.
std::vector<double> parseNumberList(std::string_view text, const std::string &name);
// "azimuth,tilt,both", names from kRateAxisNames.
std::vector<RateAxis> parseRateAxisList(std::string_view text, const std::string &name);

// The lists as the parsers read them back: "0.05,0.1,5", "azimuth,tilt". Numbers in the
// shortest form that reads back as the same double.
std::string numberListText(const std::vector<double> &values, std::string_view separator = ",");
std::string rateAxisListText(const std::vector<RateAxis> &axes, std::string_view separator = ",");

// acceptance.include as typed, "sensitivity,rate" (empty entries dropped, so "" is none),
// checked by acceptanceIncludeFromNames; and back.
std::vector<Procedure> parseAcceptanceIncludeList(std::string_view text);
std::string acceptanceIncludeListText(const std::vector<Procedure> &include);

} // namespace starbench
