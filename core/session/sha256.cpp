#include "core/session/sha256.h"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

namespace starbench {

// OpenSSL's EVP SHA-256: it uses the CPU's SHA extensions where there are any, about
// twenty times the speed of a portable implementation, which is what verifying a
// session of millions of captures at every opening costs.
struct Sha256::Impl {
    EVP_MD_CTX *context = nullptr;
    ~Impl() { EVP_MD_CTX_free(context); }
};

namespace {

// Fetched once: an EVP_sha256() given to every new hash is looked up in the provider's
// store again each time, which a chain check of 200 000 links does 200 000 times.
const EVP_MD *sha256Method()
{
    static const EVP_MD *const fetched = EVP_MD_fetch(nullptr, "SHA256", nullptr);
    return fetched != nullptr ? fetched : EVP_sha256();
}

std::string hexOf(const unsigned char *digest, unsigned int size)
{
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(2 * size);
    for (unsigned int i = 0; i < size; ++i) {
        out.push_back(kHex[digest[i] >> 4]);
        out.push_back(kHex[digest[i] & 0xf]);
    }
    return out;
}

} // namespace

Sha256::Sha256() : impl_(std::make_unique<Impl>())
{
    impl_->context = EVP_MD_CTX_new();
    if (impl_->context == nullptr || EVP_DigestInit_ex2(impl_->context, sha256Method(), nullptr) != 1)
        throw std::runtime_error("SHA-256: the hash cannot be set up (libcrypto)");
}

Sha256::~Sha256() = default;

void Sha256::add(const void *data, std::size_t size)
{
    if (size > 0 && EVP_DigestUpdate(impl_->context, data, size) != 1)
        throw std::runtime_error("SHA-256: the hash refused its input (libcrypto)");
}

std::string Sha256::hex() const
{
    // Finishing a copy leaves this hash open to more input, as hex() always has.
    EVP_MD_CTX *copy = EVP_MD_CTX_new();
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    const bool ok = copy != nullptr && EVP_MD_CTX_copy_ex(copy, impl_->context) == 1
                    && EVP_DigestFinal_ex(copy, digest.data(), &size) == 1;
    EVP_MD_CTX_free(copy);
    if (!ok)
        throw std::runtime_error("SHA-256: the hash cannot be finished (libcrypto)");
    return hexOf(digest.data(), size);
}

std::string Sha256::finishHex()
{
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(impl_->context, digest.data(), &size) != 1)
        throw std::runtime_error("SHA-256: the hash cannot be finished (libcrypto)");
    return hexOf(digest.data(), size);
}

} // namespace starbench
