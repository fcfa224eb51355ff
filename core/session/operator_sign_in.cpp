#include "core/session/operator_sign_in.h"

namespace starbench {
namespace {
constexpr std::string_view kPrefix = "operator signed in: ";
constexpr std::string_view kRole = ", role: ";
constexpr std::string_view kAt = ", at ";
} // namespace

std::string operatorSignInEventText(const OperatorSignInRecord &sign_in)
{
    return std::string(kPrefix) + sign_in.name + std::string(kRole) + sign_in.role + std::string(kAt) +
           sign_in.signed_in_utc;
}

std::optional<OperatorSignInRecord> operatorSignInOf(const std::vector<EventRecord> &events)
{
    for (const EventRecord &event : events) {
        const std::string &text = event.text;
        if (text.rfind(kPrefix, 0) != 0)
            continue;
        // The name is the operator's free text: the role and the time are found from the end.
        const std::size_t at = text.rfind(kAt);
        const std::size_t role = text.rfind(kRole, at);
        if (at == std::string::npos || role == std::string::npos || role < kPrefix.size())
            continue;
        OperatorSignInRecord record;
        record.name = text.substr(kPrefix.size(), role - kPrefix.size());
        record.role = text.substr(role + kRole.size(), at - role - kRole.size());
        record.signed_in_utc = text.substr(at + kAt.size());
        return record;
    }
    return std::nullopt;
}

} // namespace starbench
