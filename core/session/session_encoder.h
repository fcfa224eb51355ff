#pragma once

#include "core/session/session_db.h"
#include "core/session/sha256.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

// The canonical byte stream the digest and the commit chain are taken over
// (docs/SESSIONS.md, "The digest"): u64 little-endian, bytes = u64 length then the bytes,
// each value a storage-class tag and its bits.
namespace starbench::session_encoding {

// Buffers the encoding so the hash sees large blocks, not one call per field.
class Encoder {
public:
    void u8(std::uint8_t value)
    {
        buffer_[used_++] = static_cast<char>(value);
        flushIfFull();
    }
    void u64(std::uint64_t value)
    {
        for (int i = 0; i < 8; ++i)
            buffer_[used_ + static_cast<std::size_t>(i)] = static_cast<char>(value >> (8 * i)); // little-endian on every host
        used_ += 8;
        flushIfFull();
    }
    void bytes(const void *data, std::size_t size)
    {
        u64(size);
        if (size > kBlock - used_) {
            // A large value (a plan, an image) goes to the hash as it is, never copied.
            flush();
            hash_.add(data, size);
            return;
        }
        std::memcpy(buffer_.data() + used_, data, size);
        used_ += size;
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
    // Room for one more tag and u64 always stays free after a flushIfFull().
    void flushIfFull()
    {
        if (used_ >= kBlock)
            flush();
    }
    void flush()
    {
        hash_.add(buffer_.data(), used_);
        used_ = 0;
    }
    static constexpr std::size_t kBlock = 1 << 16;
    Sha256 hash_;
    std::array<char, kBlock + 16> buffer_; // not cleared: only buffer_[0, used_) is read
    std::size_t used_ = 0;
};

} // namespace starbench::session_encoding
