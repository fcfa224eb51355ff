#include "core/session/session_encoder.h"

#include <bit>

namespace starbench::session_encoding {
namespace {

using session_db::ValueType;

enum ValueTag : std::uint8_t { kNull = 0, kInteger = 1, kReal = 2, kText = 3, kBlob = 4 };

// One value of a result row: its storage class as read, then its bits.
template <typename Sink> void encodeValue(Sink &out, const session_db::Statement &row, int column)
{
    switch (row.columnType(column)) {
    case ValueType::Null:
        out.u8(kNull);
        break;
    case ValueType::Integer:
        out.u8(kInteger);
        out.u64(static_cast<std::uint64_t>(row.integer(column)));
        break;
    case ValueType::Real:
        out.u8(kReal);
        out.u64(std::bit_cast<std::uint64_t>(row.real(column)));
        break;
    case ValueType::Text: {
        out.u8(kText);
        const std::string_view text = row.textView(column); // in place, not copied
        out.bytes(text.data(), text.size());
        break;
    }
    case ValueType::Blob: {
        out.u8(kBlob);
        const auto blob = row.blob(column);
        out.bytes(blob.data(), blob.size());
        break;
    }
    }
}

} // namespace

void Encoder::value(const session_db::Statement &row, int column)
{
    encodeValue(*this, row, column);
}

void RowBuffer::take(session_db::Statement &rows)
{
    data_.clear();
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
