#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace starbench::json {

template <class E>
struct EnumName {
    E value;
    std::string_view name;
};

// The one table of the names an enum is written and read by (in files, on the command
// line, in messages), so a name is spelt in one place. Entries are in the enum's order.
template <class E, std::size_t N>
struct EnumNames {
    std::array<EnumName<E>, N> entries;

    // Throws std::invalid_argument for a value outside the table (a cast integer).
    std::string_view name(E value) const
    {
        if (const std::optional<std::string_view> found = findName(value))
            return *found;
        throw std::invalid_argument("no name for value " + std::to_string(static_cast<long long>(value)));
    }
    std::optional<std::string_view> findName(E value) const
    {
        for (const EnumName<E> &e : entries)
            if (e.value == value)
                return e.name;
        return std::nullopt;
    }
    std::optional<E> find(std::string_view text) const
    {
        for (const EnumName<E> &e : entries)
            if (e.name == text)
                return e.value;
        return std::nullopt;
    }
    // "skip, pause, abort"
    std::string known() const
    {
        std::string list;
        for (const EnumName<E> &e : entries)
            list += (list.empty() ? "" : ", ") + std::string(e.name);
        return list;
    }
    // "one of skip, pause, abort": what a reader expected
    std::string expected() const { return "one of " + known(); }
    std::vector<E> values() const
    {
        std::vector<E> all;
        for (const EnumName<E> &e : entries)
            all.push_back(e.value);
        return all;
    }
    // The value named `text`; throws std::invalid_argument
    // "WHERE: expected one of a, b, got "text"" for any other text.
    E parse(std::string_view text, std::string_view where) const
    {
        if (const std::optional<E> value = find(text))
            return *value;
        throw std::invalid_argument(std::string(where) + ": expected " + expected() + ", got \"" + std::string(text)
                                    + "\"");
    }
};

} // namespace starbench::json
