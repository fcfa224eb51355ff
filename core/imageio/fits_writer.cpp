#include "core/imageio/fits_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace starbench {
namespace {

constexpr std::size_t kBlockBytes = 2880;
constexpr std::size_t kCardBytes = 80;

std::string padTo(std::string text, std::size_t size)
{
    text.resize(size, ' ');
    return text;
}

void checkKeyword(const std::string &keyword)
{
    if (keyword.empty() || keyword.size() > 8)
        throw std::invalid_argument("FITS keyword \"" + keyword + "\" must have 1 to 8 characters");
    for (char c : keyword)
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_'))
            throw std::invalid_argument("FITS keyword \"" + keyword + "\" may hold only A-Z, 0-9, - and _");
}

std::string valueText(const FitsCard &card)
{
    if (const auto *s = std::get_if<std::string>(&card.value)) {
        std::string quoted = "'";
        for (char c : *s) {
            if (c < 0x20 || c > 0x7e)
                throw std::invalid_argument("FITS keyword " + card.keyword + ": the text may hold only printable ASCII");
            quoted += c;
            if (c == '\'')
                quoted += '\'';  // a quote inside a string is doubled
        }
        quoted = padTo(quoted, std::max<std::size_t>(quoted.size(), 9)) + "'";  // at least 8 characters
        if (quoted.size() > 70)
            throw std::invalid_argument("FITS keyword " + card.keyword + ": the text is longer than 68 characters");
        return quoted;
    }
    std::string text;
    if (const auto *b = std::get_if<bool>(&card.value))
        text = *b ? "T" : "F";
    else if (const auto *i = std::get_if<long long>(&card.value))
        text = std::to_string(*i);
    else {
        const double d = std::get<double>(card.value);
        if (!std::isfinite(d))
            throw std::invalid_argument("FITS keyword " + card.keyword + ": the value is not a finite number");
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.15G", d);
        text = buffer;
        if (text.find_first_of(".E") == std::string::npos)
            text += ".";  // a real stays a real for every reader
    }
    return std::string(20 - std::min<std::size_t>(20, text.size()), ' ') + text;  // right-aligned in columns 11-30
}

std::string cardText(const FitsCard &card)
{
    checkKeyword(card.keyword);
    std::string text = padTo(card.keyword, 8) + "= " + valueText(card);
    if (!card.comment.empty())
        text += " / " + card.comment;
    for (char c : card.comment)
        if (c < 0x20 || c > 0x7e)
            throw std::invalid_argument("FITS keyword " + card.keyword + ": the comment may hold only printable ASCII");
    if (text.size() > kCardBytes)
        text.resize(kCardBytes);  // a comment too long is cut, never the value
    return padTo(text, kCardBytes);
}

} // namespace

std::string fitsHeader16(int width, int height, const std::vector<FitsCard> &cards)
{
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("FITS image of " + std::to_string(width) + " x " + std::to_string(height)
                                    + " px: both sides must be positive");
    const std::vector<FitsCard> mandatory{
        {"SIMPLE", true, "conforms to FITS standard"},
        {"BITPIX", 16LL, "16-bit integers"},
        {"NAXIS", 2LL, "a 2-D image"},
        {"NAXIS1", static_cast<long long>(width), "columns"},
        {"NAXIS2", static_cast<long long>(height), "rows"},
        {"BZERO", 32768LL, "unsigned 16-bit pixels"},
        {"BSCALE", 1LL, ""},
    };
    std::string header;
    for (const FitsCard &card : mandatory)
        header += cardText(card);
    for (const FitsCard &card : cards) {
        for (const FitsCard &m : mandatory)
            if (m.keyword == card.keyword)
                throw std::invalid_argument("FITS keyword " + card.keyword + " is written by the writer itself");
        header += cardText(card);
    }
    header += padTo("END", kCardBytes);
    header.resize((header.size() + kBlockBytes - 1) / kBlockBytes * kBlockBytes, ' ');
    return header;
}

std::string encodeFits16(int width, int height, const std::vector<std::uint16_t> &pixels,
                         const std::vector<FitsCard> &cards)
{
    std::string bytes = fitsHeader16(width, height, cards);
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (pixels.size() != count)
        throw std::invalid_argument("FITS image of " + std::to_string(width) + " x " + std::to_string(height)
                                    + " px given " + std::to_string(pixels.size()) + " pixels");
    const std::size_t data_at = bytes.size();
    bytes.resize(data_at + (count * 2 + kBlockBytes - 1) / kBlockBytes * kBlockBytes, '\0');
    char *data = bytes.data() + data_at;
    for (std::size_t i = 0; i < count; ++i) {
        const auto stored = static_cast<std::uint16_t>(pixels[i] ^ 0x8000u);  // value - 32768, two's complement
        data[2 * i] = static_cast<char>(stored >> 8);
        data[2 * i + 1] = static_cast<char>(stored & 0xff);
    }
    return bytes;
}

} // namespace starbench
