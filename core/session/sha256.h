#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace starbench {

// An incremental SHA-256, for the digest a closed session carries over its raw data.
class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256 &) = delete;
    Sha256 &operator=(const Sha256 &) = delete;
    void add(const void *data, std::size_t size);
    void add(std::string_view text) { add(text.data(), text.size()); }
    std::string hex() const;  // lower-case, 64 characters
    // hex() without the copy it finishes: the hash takes no more input after it.
    std::string finishHex();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace starbench
