#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace starbench {

// A JSON text whose top-level object has one large array member, split so that the rest
// and each element can be parsed on their own: a plan of 200 000 steps is 86 MB of text,
// and one document of it costs Qt's parser about 230 MB, one element at a time a few KB.
struct SplitJsonArray {
    std::string rest;                     // the text with the member's value replaced by []
    std::vector<std::string_view> elements;  // the array's elements, into the text, trimmed
};

// nullopt when the text's top-level object has no member `key` whose value is an array, or
// when the text's brackets and strings do not balance; the caller then parses the whole
// text, and that parser reports what is wrong. Each element is only delimited here: it is
// valid JSON only if its own parse says so.
std::optional<SplitJsonArray> splitTopLevelArray(std::string_view json, std::string_view key);

} // namespace starbench
