#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace starbench::files {

// A key that appears twice in one JSON object. Qt's QJsonDocument (like most parsers)
// silently keeps the last one, so a configuration file with a repeated key would run with
// a value its author may not have meant.
struct DuplicateJsonKey {
    std::string key;     // as the parser sees it (escapes resolved)
    std::string object;  // the object's place: "" for the top level, "devices.turntable", "frames[2]"
    std::size_t line = 0;  // 1-based line of the second occurrence
};

// Walks the raw text for the first key repeated within one object. Text that is not JSON
// ends the walk without a finding (the JSON parser reports it); so does nesting deeper than
// 1024, which Qt's parser refuses.
std::optional<DuplicateJsonKey> findDuplicateJsonKey(std::string_view json);

// Throws std::invalid_argument "<source>: duplicate key "<key>" in <object> (line N): ..."
// for the first duplicate key.
void rejectDuplicateJsonKeys(std::string_view json, const std::string &source);

} // namespace starbench::files
