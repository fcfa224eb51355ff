#include "core/archive/archive_copy.h"

#include "core/archive/archive_connection.h"

#include <bit>
#include <cstring>

namespace starbench::archive::copy_binary {
namespace {

constexpr char kSignature[11] = {'P', 'G', 'C', 'O', 'P', 'Y', '\n', '\377', '\r', '\n', '\0'};
constexpr std::size_t kHeaderSize = sizeof kSignature + 4 + 4; // flags, header extension length

void bigEndian(std::string &out, std::uint64_t value, int bytes)
{
    for (int i = bytes - 1; i >= 0; --i)
        out += static_cast<char>((value >> (8 * i)) & 0xff);
}

std::uint64_t readBigEndian(const char *data, int bytes)
{
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i)
        value = (value << 8) | static_cast<unsigned char>(data[i]);
    return value;
}

} // namespace

void appendHeader(std::string &out)
{
    out.append(kSignature, sizeof kSignature);
    bigEndian(out, 0, 4); // flags: no OIDs
    bigEndian(out, 0, 4); // no header extension
}

void appendTupleStart(std::string &out, int fields)
{
    bigEndian(out, static_cast<std::uint64_t>(fields), 2);
}

void appendNull(std::string &out)
{
    bigEndian(out, 0xffffffffu, 4);
}

void appendInteger(std::string &out, std::int64_t value)
{
    bigEndian(out, 8, 4);
    bigEndian(out, static_cast<std::uint64_t>(value), 8);
}

void appendReal(std::string &out, double value)
{
    bigEndian(out, 8, 4);
    bigEndian(out, std::bit_cast<std::uint64_t>(value), 8);
}

void appendBytes(std::string &out, const void *data, std::size_t size)
{
    bigEndian(out, static_cast<std::uint64_t>(size), 4);
    out.append(static_cast<const char *>(data), size);
}

void appendTrailer(std::string &out)
{
    bigEndian(out, 0xffff, 2);
}

std::int64_t integerOf(const Field &field, std::string_view what)
{
    if (field.bytes.size() != 8)
        throw ArchiveError("archive: " + std::string(what) + ": an integer of " +
                           std::to_string(field.bytes.size()) + " bytes, not 8");
    return static_cast<std::int64_t>(readBigEndian(field.bytes.data(), 8));
}

double realOf(const Field &field, std::string_view what)
{
    if (field.bytes.size() != 8)
        throw ArchiveError("archive: " + std::string(what) + ": a double of " +
                           std::to_string(field.bytes.size()) + " bytes, not 8");
    return std::bit_cast<double>(readBigEndian(field.bytes.data(), 8));
}

Reader::Reader(std::size_t columns, std::string what, Visit visit)
    : columns_(columns), what_(std::move(what)), visit_(std::move(visit))
{
    fields_.resize(columns_);
}

void Reader::feed(std::string_view chunk)
{
    pending_.append(chunk.data(), chunk.size());
    const std::size_t used = parse();
    pending_.erase(0, used);
}

std::size_t Reader::parse()
{
    std::size_t at = 0;
    const std::size_t size = pending_.size();
    const char *data = pending_.data();
    if (!header_done_) {
        if (size < kHeaderSize)
            return 0;
        if (std::memcmp(data, kSignature, sizeof kSignature) != 0)
            throw ArchiveError("archive: " + what_ + ": not a binary COPY stream");
        const auto extension = static_cast<std::size_t>(readBigEndian(data + kHeaderSize - 4, 4));
        if (size < kHeaderSize + extension)
            return 0;
        at = kHeaderSize + extension;
        header_done_ = true;
    }
    while (!trailer_seen_) {
        std::size_t p = at;
        if (size - p < 2)
            break;
        const auto count = static_cast<std::int16_t>(readBigEndian(data + p, 2));
        p += 2;
        if (count == -1) {
            trailer_seen_ = true;
            at = p;
            break;
        }
        if (static_cast<std::size_t>(count) != columns_)
            throw ArchiveError("archive: " + what_ + ": a row of " + std::to_string(count) + " fields, not " +
                               std::to_string(columns_));
        bool complete = true;
        for (std::size_t c = 0; c < columns_; ++c) {
            if (size - p < 4) {
                complete = false;
                break;
            }
            const auto length = static_cast<std::int32_t>(readBigEndian(data + p, 4));
            p += 4;
            if (length < 0) {
                fields_[c] = Field{true, {}};
                continue;
            }
            if (size - p < static_cast<std::size_t>(length)) {
                complete = false;
                break;
            }
            fields_[c] = Field{false, std::string_view(data + p, static_cast<std::size_t>(length))};
            p += static_cast<std::size_t>(length);
        }
        if (!complete)
            break; // the rest of the row comes with the next chunk
        visit_(fields_);
        at = p;
    }
    return at;
}

void Reader::finish() const
{
    if (!trailer_seen_)
        throw ArchiveError("archive: " + what_ + ": the COPY stream ended without its trailer");
}

} // namespace starbench::archive::copy_binary
