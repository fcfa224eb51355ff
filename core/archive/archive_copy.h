#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

// PostgreSQL's binary COPY format, as the push writes it and the digest and the pull read it:
// a signature header, then one tuple per row (a field count, then each field as a length,
// -1 for NULL, and its bytes: bigint and double precision as 8 big-endian bytes, text and
// bytea as they are), then a -1 trailer. Values keep their bits; nothing is parsed as text.
namespace starbench::archive::copy_binary {

void appendHeader(std::string &out);
void appendTupleStart(std::string &out, int fields);
void appendNull(std::string &out);
void appendInteger(std::string &out, std::int64_t value);
void appendReal(std::string &out, double value);
void appendBytes(std::string &out, const void *data, std::size_t size); // text and bytea
void appendTrailer(std::string &out);

// One field of a tuple read back: valid during the visit only.
struct Field {
    bool null = false;
    std::string_view bytes;
};
std::int64_t integerOf(const Field &field, std::string_view what);
double realOf(const Field &field, std::string_view what);

// Reads a binary COPY stream fed in chunks of any size, calling `visit` once per tuple.
class Reader {
public:
    using Visit = std::function<void(std::span<const Field> fields)>;
    Reader(std::size_t columns, std::string what, Visit visit);
    void feed(std::string_view chunk);
    // Throws unless the stream ended with its trailer.
    void finish() const;

private:
    std::size_t parse(); // returns the bytes consumed
    std::size_t columns_;
    std::string what_;
    Visit visit_;
    std::string pending_;
    std::vector<Field> fields_;
    bool header_done_ = false;
    bool trailer_seen_ = false;
};

} // namespace starbench::archive::copy_binary
