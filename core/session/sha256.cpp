#include "core/session/sha256.h"

#include <QCryptographicHash>

namespace starbench {

struct Sha256::Impl {
    QCryptographicHash hash{QCryptographicHash::Sha256};
};

Sha256::Sha256() : impl_(std::make_unique<Impl>()) {}
Sha256::~Sha256() = default;

void Sha256::add(const void *data, std::size_t size)
{
    impl_->hash.addData(QByteArrayView(static_cast<const char *>(data), static_cast<qsizetype>(size)));
}

std::string Sha256::hex() const
{
    return impl_->hash.result().toHex().toStdString();
}

} // namespace starbench
