#pragma once

#include "core/json/enum_names.h"
#include "core/json/json_error.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace starbench::json {

// The numbers a field accepts, with the unit a message names ("a number above 0 ms").
// Every number read is finite whatever the range.
struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false;  // min itself refused
    bool max_open = false;
    std::string unit;       // "ms", "deg", "px"; "" for a count

    static Range any(std::string unit = {});
    static Range above(double min, std::string unit = {});
    static Range atLeast(double min, std::string unit = {});
    static Range between(double min, double max, std::string unit = {});

    bool contains(double value) const;
    // "", "above 0 ms", "at least 1", "in 1 .. 65535", "in 0 .. 180 deg (180 excluded)",
    // "in 0 .. 180 deg (0 and 180 excluded)", "in s" (any number, in seconds)
    std::string describe() const;
};

// "a string \"abc\"", "a number 12", "true", "null", "an array", "an object", "nothing".
std::string describeValue(const QJsonValue &value);

class JsonArrayReader;

// Reads the fields of one JSON object, each checked for its type and range where it is
// read; every error is a JsonFieldError naming the source and the field's full path.
// The reader remembers the keys read, so that refuseUnread() can refuse the others.
class JsonObjectReader {
public:
    JsonObjectReader(QJsonObject object, std::string source, std::string path);

    const std::string &source() const { return source_; }
    const std::string &path() const { return path_; }   // "" at the top level
    std::string pathOf(std::string_view key) const;
    const QJsonObject &raw() const { return object_; }
    bool has(std::string_view key) const;

    [[noreturn]] void fail(std::string_view key, const std::string &expected, const std::string &got) const;
    [[noreturn]] void failHere(const std::string &expected, const std::string &got) const;  // the object itself

    // The value (undefined when absent), marked read.
    QJsonValue take(std::string_view key);
    // The value, marked read; absent: fail(key, expected, "nothing").
    QJsonValue require(std::string_view key, const std::string &expected);

    double number(std::string_view key, const Range &range = {});
    std::optional<double> optionalNumber(std::string_view key, const Range &range = {});
    // A whole number within range (and within int).
    int integer(std::string_view key, const Range &range = {});
    std::optional<int> optionalInteger(std::string_view key, const Range &range = {});
    // A whole number of up to 2^53 (a seed), or with digits_allowed also a string of decimal
    // digits for any 64-bit value.
    std::uint64_t unsignedInteger(std::string_view key, bool digits_allowed = false);
    std::optional<std::uint64_t> optionalUnsignedInteger(std::string_view key, bool digits_allowed = false);
    bool boolean(std::string_view key);
    std::optional<bool> optionalBoolean(std::string_view key);
    // non_empty refuses "" ("expected a non-empty string, got a string \"\"").
    std::string string(std::string_view key, bool non_empty = false);
    std::optional<std::string> optionalString(std::string_view key, bool non_empty = false);
    JsonObjectReader object(std::string_view key, const std::string &missing_hint = {});
    std::optional<JsonObjectReader> optionalObject(std::string_view key);
    JsonArrayReader array(std::string_view key);
    std::optional<JsonArrayReader> optionalArray(std::string_view key);

    template <class E, std::size_t N>
    E choice(std::string_view key, const EnumNames<E, N> &names)
    {
        return *choiceOf(key, names, true);
    }
    template <class E, std::size_t N>
    std::optional<E> optionalChoice(std::string_view key, const EnumNames<E, N> &names)
    {
        return choiceOf(key, names, false);
    }

    // Refuses the first key that was not read: "expected one of KNOWN, got an unknown key"
    // (KNOWN: "profile, seed, set", or a sentence where the keys belong).
    void refuseUnread(const std::string &known) const;
    // Refuses the first key not in `known`, whether read or not.
    void refuseUnknown(std::initializer_list<std::string_view> known) const;

private:
    template <class E, std::size_t N>
    std::optional<E> choiceOf(std::string_view key, const EnumNames<E, N> &names, bool required)
    {
        const std::optional<std::string> text = required ? std::optional(string(key)) : optionalString(key);
        if (!text)
            return std::nullopt;
        if (const std::optional<E> value = names.find(*text))
            return value;
        fail(key, names.expected(), "\"" + *text + "\"");
    }
    // `shown`: the range the message names (an integer's is also bounded by int's).
    const QJsonValue &checked(std::string_view key, const QJsonValue &value, const Range &range, bool whole,
                              const Range &shown) const;

    QJsonObject object_;
    std::string source_;
    std::string path_;
    std::set<QString> read_;
};

// Reads the elements of one JSON array; paths are "parent[i]".
class JsonArrayReader {
public:
    JsonArrayReader(QJsonArray array, std::string source, std::string path);

    std::size_t size() const { return std::size_t(array_.size()); }
    bool empty() const { return array_.isEmpty(); }
    const std::string &path() const { return path_; }
    std::string pathOf(std::size_t index) const { return indexPath(path_, index); }
    const QJsonValue at(std::size_t index) const { return array_.at(qsizetype(index)); }

    [[noreturn]] void fail(std::size_t index, const std::string &expected, const std::string &got) const;
    [[noreturn]] void failHere(const std::string &expected, const std::string &got) const;

    JsonObjectReader object(std::size_t index) const;
    std::string string(std::size_t index) const;

private:
    QJsonArray array_;
    std::string source_;
    std::string path_;
};

// The text as one JSON object. Throws JsonFieldError for text that is not JSON ("expected
// JSON, got malformed JSON at offset N (reason)"), a top level that is not an object, and a key repeated in
// one object ("PATH.key: expected each key once, got a second \"key\" (line N)").
JsonObjectReader parseJsonObject(std::string_view text, const std::string &source);

// Throws the JsonFieldError parseJsonObject throws for the first key repeated in one
// object of the text (for a text parsed in parts).
void refuseDuplicateKeys(std::string_view text, const std::string &source);

// The file read whole (at most files::kMaxConfigFileBytes, regular files only; see
// hal/files/bounded_read.h) and parsed as parseJsonObject does, `source` naming it.
// Throws std::invalid_argument "cannot read WHAT PATH: reason" for a file not read.
JsonObjectReader readJsonObjectFile(const std::filesystem::path &path, std::string_view what,
                                    const std::string &source);

} // namespace starbench::json
