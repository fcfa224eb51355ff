#pragma once

#include "core/session/session_db.h"
#include "core/session/sha256.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

// The canonical byte stream the digest and the commit chain are taken over
// (docs/SESSIONS.md, "The digest"): u64 little-endian, bytes = u64 length then the bytes,
// each value a storage-class tag and its bits.
namespace starbench::session_encoding {

// The storage-class tag that comes before every value.
enum ValueTag : std::uint8_t { kNull = 0, kInteger = 1, kReal = 2, kText = 3, kBlob = 4 };

// Rows encoded ahead of their count, which the encoding puts first: a step's rows are few,
// and one query where a count and a query were halves the statements a chain check runs.
class RowBuffer {
public:
    void u8(std::uint8_t value)
    {
        room(1);
        data_[used_++] = static_cast<char>(value);
    }
    void u64(std::uint64_t value)
    {
        room(8);
        for (int i = 0; i < 8; ++i)
            data_[used_ + static_cast<std::size_t>(i)] = static_cast<char>(value >> (8 * i)); // little-endian
        used_ += 8;
    }
    void bytes(const void *data, std::size_t size)
    {
        u64(size);
        room(size);
        if (size > 0)
            std::memcpy(data_.data() + used_, data, size);
        used_ += size;
    }
    // Every row of `rows` (already bound, not yet stepped), replacing what was held.
    void take(session_db::Statement &rows);
    std::uint64_t rowCount() const { return rows_; }
    std::string_view encoded() const { return std::string_view(data_.data(), used_); }

private:
    // Written in place, the buffer grown (and kept) as needed: not a string appended to
    // byte by byte, which was a fifth of a chain check.
    void room(std::size_t size)
    {
        if (size > data_.size() - used_)
            data_.resize(std::max(2 * data_.size(), used_ + size + 4096));
    }
    std::string data_; // only data_[0, used_) is the encoding
    std::size_t used_ = 0;
    std::uint64_t rows_ = 0;
};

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
        raw(std::string_view(static_cast<const char *>(data), size));
    }
    void bytes(std::string_view text) { bytes(text.data(), text.size()); }
    // As bytes, without the length: rows already encoded.
    void raw(std::string_view encoded)
    {
        if (encoded.empty())
            return;  // an empty view may hold no pointer, which memcpy must not be given
        if (encoded.size() > kBlock - used_) {
            // A large value (a plan, an image) goes to the hash as it is, never copied.
            flush();
            hash_.add(encoded.data(), encoded.size());
            return;
        }
        std::memcpy(buffer_.data() + used_, encoded.data(), encoded.size());
        used_ += encoded.size();
        flushIfFull();
    }
    // One value of a result row: its storage class as read, then its bits.
    void value(const session_db::Statement &row, int column);
    // A text or blob value encoded as value() would, read from the file in blocks.
    void value(session_db::ValueType type, session_db::ValueReader &reader);
    // `name`, the number of rows, then every row of `rows` (already bound, not yet stepped).
    void table(std::string_view name, std::uint64_t row_count, session_db::Statement &rows);
    // `name`, then the rows `rows` holds, counted.
    void table(std::string_view name, const RowBuffer &rows)
    {
        bytes(name);
        u64(rows.rowCount());
        raw(rows.encoded());
    }
    // The digest of everything encoded; the encoder takes no more input after it.
    std::string finish()
    {
        flush();
        return hash_.finishHex();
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
