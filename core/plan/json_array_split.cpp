#include "core/plan/json_array_split.h"

namespace starbench {
namespace {

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view trimmed(std::string_view text)
{
    while (!text.empty() && isSpace(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back()))
        text.remove_suffix(1);
    return text;
}

// At an opening quote: the position after the closing one, or npos when unterminated.
std::size_t skipString(std::string_view text, std::size_t pos)
{
    for (++pos; pos < text.size(); ++pos) {
        if (text[pos] == '\\')
            ++pos;
        else if (text[pos] == '"')
            return pos + 1;
    }
    return std::string_view::npos;
}

} // namespace

std::optional<SplitJsonArray> splitTopLevelArray(std::string_view json, std::string_view key)
{
    // Depth 1 is inside the top-level object; a string there right after '{' or ',' is a key.
    int depth = 0;
    bool expect_key = false;
    bool key_matched = false;  // the last key at depth 1 was `key`, its value not yet begun
    std::size_t array_begin = std::string_view::npos, array_end = std::string_view::npos;
    std::size_t element_begin = 0;
    SplitJsonArray split;
    for (std::size_t pos = 0; pos < json.size();) {
        const char c = json[pos];
        if (c == '"') {
            const std::size_t end = skipString(json, pos);
            if (end == std::string_view::npos)
                return std::nullopt;
            if (depth == 1 && expect_key) {
                key_matched = array_begin == std::string_view::npos && json.substr(pos + 1, end - pos - 2) == key;
                expect_key = false;
            } else {
                key_matched = false;
            }
            pos = end;
            continue;
        }
        const bool in_array = array_begin != std::string_view::npos && array_end == std::string_view::npos;
        switch (c) {
        case '{':
        case '[':
            if (depth == 1 && key_matched && c == '[') {
                array_begin = pos;
                element_begin = pos + 1;
            }
            key_matched = false;
            expect_key = c == '{' && depth == 0;
            ++depth;
            break;
        case '}':
        case ']':
            if (depth == 0)
                return std::nullopt;
            --depth;
            if (in_array && depth == 1) {
                const std::string_view last = trimmed(json.substr(element_begin, pos - element_begin));
                if (!last.empty() || !split.elements.empty())
                    split.elements.push_back(last);  // an empty last one is refused by its own parse
                array_end = pos + 1;
            }
            break;
        case ',':
            if (depth == 1)
                expect_key = true;
            if (in_array && depth == 2) {
                split.elements.push_back(trimmed(json.substr(element_begin, pos - element_begin)));
                element_begin = pos + 1;
            }
            break;
        case ':':
            break;
        default:
            if (!isSpace(c))
                key_matched = false;
            break;
        }
        ++pos;
    }
    if (depth != 0 || array_end == std::string_view::npos)
        return std::nullopt;
    split.rest.reserve(json.size() - (array_end - array_begin) + 2);
    split.rest.append(json.substr(0, array_begin)).append("[]").append(json.substr(array_end));
    return split;
}

} // namespace starbench
