#include "core/json/json_error.h"

#include <sstream>

namespace starbench::json {
namespace {

std::string message(const std::string &source, const std::string &path, const std::string &expected,
                    const std::string &got)
{
    return source + ": " + (path.empty() ? "" : path + ": ") + "expected " + expected + ", got " + got;
}

} // namespace

JsonFieldError::JsonFieldError(std::string source, std::string path, std::string expected, std::string got)
    : std::invalid_argument(message(source, path, expected, got)), source_(std::move(source)), path_(std::move(path)),
      expected_(std::move(expected)), got_(std::move(got))
{
}

std::string keyPath(const std::string &parent, const std::string &key)
{
    return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string &parent, std::size_t index)
{
    return parent + "[" + std::to_string(index) + "]";
}

std::string formatNumber(double value)
{
    std::ostringstream text;
    text.precision(10);
    text << value;
    return text.str();
}

} // namespace starbench::json
