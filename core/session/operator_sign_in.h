#pragma once

#include "core/session/session_records.h"

#include <optional>
#include <string>
#include <vector>

namespace starbench {

// Who ran a session and in what role. The header keeps the operator's name
// (SessionIdentity::operator_name); the role and the time of the sign-in are one event of
// the session's log, so they are covered by its digest like the rest of the run and need
// no new header column: "operator signed in: A. Tester, role: technician, at 2026-03-01T08:00:00Z".
struct OperatorSignInRecord {
    std::string name;
    std::string role;
    std::string signed_in_utc;  // ISO 8601
};

std::string operatorSignInEventText(const OperatorSignInRecord &sign_in);

// The first sign-in recorded in `events`; nothing when none is (a session of the command
// line, or of a workstation without a sign-in).
std::optional<OperatorSignInRecord> operatorSignInOf(const std::vector<EventRecord> &events);

} // namespace starbench
