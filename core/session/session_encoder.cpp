#include "core/session/session_encoder.h"

#include <bit>

namespace starbench::session_encoding {
namespace {

using session_db::ValueType;

enum ValueTag : std::uint8_t { kNull = 0, kInteger = 1, kReal = 2, kText = 3, kBlob = 4 };

} // namespace

void Encoder::value(const session_db::Statement &row, int column)
{
    switch (row.columnType(column)) {
    case ValueType::Null:
        u8(kNull);
        break;
    case ValueType::Integer:
        u8(kInteger);
        u64(static_cast<std::uint64_t>(row.integer(column)));
        break;
    case ValueType::Real:
        u8(kReal);
        u64(std::bit_cast<std::uint64_t>(row.real(column)));
        break;
    case ValueType::Text: {
        u8(kText);
        const std::string_view text = row.textView(column); // in place, not copied
        bytes(text.data(), text.size());
        break;
    }
    case ValueType::Blob: {
        u8(kBlob);
        const auto blob = row.blob(column);
        bytes(blob.data(), blob.size());
        break;
    }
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
