#include "hal/files/json_duplicate_keys.h"

#include <set>
#include <stdexcept>
#include <vector>

namespace starbench::files {
namespace {

constexpr std::size_t kMaxDepth = 1024;

// One open object or array and what has been seen in it.
struct Container {
    bool is_object = false;
    std::string place;          // path of this container
    std::set<std::string> keys; // objects: every key so far
    std::string last_key;       // objects: the key whose value comes next
    std::size_t index = 0;      // arrays: the element being read
    bool expect_key = false;    // objects: the next string is a key
};

void appendUtf8(std::string &out, unsigned code_point)
{
    if (code_point < 0x80) {
        out += char(code_point);
    } else if (code_point < 0x800) {
        out += char(0xC0 | (code_point >> 6));
        out += char(0x80 | (code_point & 0x3F));
    } else if (code_point < 0x10000) {
        out += char(0xE0 | (code_point >> 12));
        out += char(0x80 | ((code_point >> 6) & 0x3F));
        out += char(0x80 | (code_point & 0x3F));
    } else {
        out += char(0xF0 | (code_point >> 18));
        out += char(0x80 | ((code_point >> 12) & 0x3F));
        out += char(0x80 | ((code_point >> 6) & 0x3F));
        out += char(0x80 | (code_point & 0x3F));
    }
}

class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    std::optional<DuplicateJsonKey> run()
    {
        std::vector<Container> stack;
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n')
                ++line_;
            if (c == '"') {
                const std::size_t line = line_;
                std::optional<std::string> value = readString();
                if (!value)
                    return std::nullopt;
                if (!stack.empty() && stack.back().is_object && stack.back().expect_key) {
                    Container &object = stack.back();
                    object.expect_key = false;
                    if (!object.keys.insert(*value).second)
                        return DuplicateJsonKey{*value, object.place, line};
                    object.last_key = std::move(*value);
                }
                continue;
            }
            ++pos_;
            switch (c) {
            case '{':
            case '[': {
                if (stack.size() >= kMaxDepth)
                    return std::nullopt;
                Container next;
                next.is_object = c == '{';
                next.expect_key = next.is_object;
                next.place = stack.empty() ? std::string() : childPlace(stack.back());
                stack.push_back(std::move(next));
                break;
            }
            case '}':
            case ']':
                if (stack.empty())
                    return std::nullopt;
                stack.pop_back();
                break;
            case ',':
                if (stack.empty())
                    return std::nullopt;
                if (stack.back().is_object)
                    stack.back().expect_key = true;
                else
                    ++stack.back().index;
                break;
            default: break;
            }
        }
        return std::nullopt;
    }

private:
    static std::string childPlace(const Container &parent)
    {
        if (!parent.is_object)
            return parent.place + "[" + std::to_string(parent.index) + "]";
        return parent.place.empty() ? parent.last_key : parent.place + "." + parent.last_key;
    }

    // At the opening quote; leaves pos_ after the closing one. nullopt: unterminated.
    std::optional<std::string> readString()
    {
        std::string out;
        ++pos_;
        while (pos_ < text_.size()) {
            const char c = text_[pos_++];
            if (c == '"')
                return out;
            if (c == '\n')
                ++line_;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= text_.size())
                return std::nullopt;
            const char e = text_[pos_++];
            switch (e) {
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                std::optional<unsigned> unit = hex4();
                if (!unit)
                    return std::nullopt;
                unsigned code_point = *unit;
                if (code_point >= 0xD800 && code_point < 0xDC00 && pos_ + 1 < text_.size() && text_[pos_] == '\\'
                    && text_[pos_ + 1] == 'u') {
                    const std::size_t saved = pos_;
                    pos_ += 2;
                    const std::optional<unsigned> low = hex4();
                    if (low && *low >= 0xDC00 && *low < 0xE000)
                        code_point = 0x10000 + ((code_point - 0xD800) << 10) + (*low - 0xDC00);
                    else
                        pos_ = saved;
                }
                appendUtf8(out, code_point);
                break;
            }
            default: out += e; break;  // \" \\ \/
            }
        }
        return std::nullopt;
    }

    std::optional<unsigned> hex4()
    {
        if (pos_ + 4 > text_.size())
            return std::nullopt;
        unsigned value = 0;
        for (int i = 0; i < 4; ++i) {
            const char h = text_[pos_++];
            value <<= 4;
            if (h >= '0' && h <= '9')
                value |= unsigned(h - '0');
            else if (h >= 'a' && h <= 'f')
                value |= unsigned(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                value |= unsigned(h - 'A' + 10);
            else
                return std::nullopt;
        }
        return value;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

} // namespace

std::optional<DuplicateJsonKey> findDuplicateJsonKey(std::string_view json)
{
    return Scanner(json).run();
}

void rejectDuplicateJsonKeys(std::string_view json, const std::string &source)
{
    const std::optional<DuplicateJsonKey> duplicate = findDuplicateJsonKey(json);
    if (!duplicate)
        return;
    const std::string object = duplicate->object.empty() ? "the top-level object" : "\"" + duplicate->object + "\"";
    throw std::invalid_argument(source + ": duplicate key \"" + duplicate->key + "\" in " + object + " (line "
                                + std::to_string(duplicate->line)
                                + "); each key may appear once in an object, remove one of them");
}

} // namespace starbench::files
