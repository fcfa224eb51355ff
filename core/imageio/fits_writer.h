#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace starbench {

// One header card: a keyword (up to 8 characters, A-Z 0-9 - _), its value and a comment.
// A string value is written quoted, a bool as T/F, numbers as FITS numbers.
struct FitsCard {
    std::string keyword;
    std::variant<std::string, double, long long, bool> value;
    std::string comment;
};

// Encodes a 16-bit unsigned image as a FITS primary array (FITS 4.0): the header of
// SIMPLE, BITPIX 16, NAXIS 2, NAXIS1 (width), NAXIS2 (height), BZERO 32768, BSCALE 1 and
// the given cards, 80-character cards in 2880-byte blocks ended by END and padded with
// spaces; the data as big-endian signed 16-bit (value - 32768), padded with zeros to a
// whole block. Row 0 of `pixels` is written first (FITS row 1). The bytes of the whole
// file, for hal/files/atomic_write.h to write whole or not at all. Throws
// std::invalid_argument for a bad size or card, naming the keyword.
std::string encodeFits16(int width, int height, const std::vector<std::uint16_t> &pixels,
                         const std::vector<FitsCard> &cards);

// The header alone, as encodeFits16 writes it (a whole number of 2880-byte blocks).
std::string fitsHeader16(int width, int height, const std::vector<FitsCard> &cards);

} // namespace starbench
