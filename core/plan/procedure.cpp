#include "core/plan/plan.h"

#include <array>
#include <utility>

namespace starbench {
namespace {

constexpr std::array<std::pair<Procedure, std::string_view>, 5> kNames{{
    {Procedure::TeStatic, "te-static"},
    {Procedure::TeSingle, "te-single"},
    {Procedure::Hsfe, "hsfe"},
    {Procedure::Lsfe, "lsfe"},
    {Procedure::Acceptance, "acceptance"},
}};

} // namespace

std::string procedureName(Procedure procedure)
{
    for (const auto &[p, name] : kNames)
        if (p == procedure)
            return std::string(name);
    return "unknown";
}

std::optional<Procedure> procedureFromName(std::string_view name)
{
    for (const auto &[p, n] : kNames)
        if (n == name)
            return p;
    return std::nullopt;
}

} // namespace starbench
