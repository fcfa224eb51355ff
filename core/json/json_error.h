#pragma once

#include <stdexcept>
#include <string>

namespace starbench::json {

// Every error in a configuration file, of one shape:
//   "SOURCE: PATH: expected EXPECTED, got GOT"
// SOURCE names the file ("bench.json", "plan"), PATH the key with its parents and array
// indices ("devices.turntable.port", "steps[3].captures"); at the top level there is no
// "PATH: ". EXPECTED says what would have been accepted (type, range and unit, the known
// names); GOT what was there ("nothing" for a missing key, "an unknown key").
class JsonFieldError : public std::invalid_argument {
public:
    JsonFieldError(std::string source, std::string path, std::string expected, std::string got);

    const std::string &source() const { return source_; }
    const std::string &path() const { return path_; }
    const std::string &expected() const { return expected_; }
    const std::string &got() const { return got_; }

private:
    std::string source_;
    std::string path_;
    std::string expected_;
    std::string got_;
};

// "parent.key", or "key" under the top level.
std::string keyPath(const std::string &parent, const std::string &key);
// "parent[index]".
std::string indexPath(const std::string &parent, std::size_t index);
// A number as a message shows it: up to 10 significant digits ("0.25", "1e+12").
std::string formatNumber(double value);

} // namespace starbench::json
