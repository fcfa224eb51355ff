#include "core/session/session_encoder.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace starbench::session_encoding {
namespace {

using session_db::ValueType;

// One value of a result row: its storage class as read, then its bits.
template <typename Sink> void encodeValue(Sink &out, const session_db::Statement &row, int column)
{
    const session_db::Statement::Value value = row.value(column);
    switch (value.type) {
    case ValueType::Null:
        out.u8(kNull);
        break;
    case ValueType::Integer:
        out.u8(kInteger);
        out.u64(static_cast<std::uint64_t>(value.integer));
        break;
    case ValueType::Real:
        out.u8(kReal);
        out.u64(std::bit_cast<std::uint64_t>(value.real));
        break;
    case ValueType::Text:
        out.u8(kText);
        out.bytes(value.bytes.data(), value.bytes.size()); // in place, not copied
        break;
    case ValueType::Blob:
        out.u8(kBlob);
        out.bytes(value.bytes.data(), value.bytes.size());
        break;
    }
}

} // namespace

void Encoder::value(const session_db::Statement &row, int column)
{
    encodeValue(*this, row, column);
}

void Encoder::value(ValueType type, session_db::ValueReader &reader)
{
    if (type != ValueType::Text && type != ValueType::Blob)
        throw std::logic_error("only text and blob values are read in blocks");
    u8(type == ValueType::Text ? kText : kBlob);
    const std::size_t size = reader.size();
    u64(size);
    flush();
    std::string block(std::min<std::size_t>(size, kBlock * 16), '\0');
    for (std::size_t offset = 0; offset < size; offset += block.size()) {
        const std::size_t n = std::min(block.size(), size - offset);
        reader.read(offset, std::span<char>(block.data(), n));
        hash_.add(block.data(), n);
    }
}

void RowBuffer::take(session_db::Statement &rows)
{
    used_ = 0;
    rows_ = 0;
    const int columns = rows.columnCount();
    while (rows.step()) {
        ++rows_;
        for (int column = 0; column < columns; ++column)
            encodeValue(*this, rows, column);
    }
}

void Encoder::table(std::string_view name, std::uint64_t row_count, session_db::Statement &rows)
{
    bytes(name);
    u64(row_count);
    const int columns = rows.columnCount();
    while (rows.step()) {
        for (int column = 0; column < columns; ++column)
            value(rows, column);
    }
}

} // namespace starbench::session_encoding
