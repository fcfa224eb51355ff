#pragma once

#include "core/session/session_db.h"
#include "core/session/sha256.h"

#include <cstdint>
#include <string>
#include <string_view>

// The canonical byte stream the digest and the commit chain are taken over
// (docs/SESSIONS.md, "The digest"): u64 little-endian, bytes = u64 length then the bytes,
// each value a storage-class tag and its bits.
namespace starbench::session_encoding {

// Buffers the encoding so the hash sees large blocks, not one call per field.
class Encoder {
public:
    void u8(std::uint8_t value) { buffer_.push_back(static_cast<char>(value)); }
    void u64(std::uint64_t value)
    {
        for (int shift = 0; shift < 64; shift += 8)
            u8(static_cast<std::uint8_t>(value >> shift)); // little-endian on every host
        flushIfFull();
    }
    void bytes(const void *data, std::size_t size)
    {
        u64(size);
        buffer_.append(static_cast<const char *>(data), size);
        flushIfFull();
    }
    void bytes(std::string_view text) { bytes(text.data(), text.size()); }
    // One value of a result row: its storage class as read, then its bits.
    void value(const session_db::Statement &row, int column);
    // `name`, the number of rows, then every row of `rows` (already bound, not yet stepped).
    void table(std::string_view name, std::uint64_t row_count, session_db::Statement &rows);
    std::string finish()
    {
        flush();
        return hash_.hex();
    }

private:
    void flushIfFull()
    {
        if (buffer_.size() >= kBlock)
            flush();
    }
    void flush()
    {
        hash_.add(buffer_.data(), buffer_.size());
        buffer_.clear();
    }
    static constexpr std::size_t kBlock = 1 << 16;
    Sha256 hash_;
    std::string buffer_;
};

} // namespace starbench::session_encoding
