#include "core/plan/acceptance_include.h"

#include "core/json/json_error.h"
#include "core/plan/procedure_names.h"

#include <algorithm>

namespace starbench {
namespace {

constexpr const char *kIncludePath = "parameters.acceptance.include";

[[noreturn]] void refuse(const std::string &source, std::size_t index, const std::string &got)
{
    throw json::JsonFieldError(source, json::indexPath(kIncludePath, index),
                               "one of " + acceptanceIncludableNames() + ", each once", got);
}

// Why `procedure` at `index` cannot be included; empty when it can.
std::string refusal(const std::vector<Procedure> &include, std::size_t index)
{
    const Procedure procedure = include[index];
    const std::string quoted = "\"" + procedureName(procedure) + "\"";
    if (procedure == Procedure::Acceptance)
        return quoted + " (the procedure itself)";
    if (!isAcceptanceIncludable(procedure))
        return quoted + " (a part of the method, always run)";
    if (std::find(include.begin(), include.begin() + static_cast<std::ptrdiff_t>(index), procedure)
        != include.begin() + static_cast<std::ptrdiff_t>(index))
        return quoted + " again";
    return {};
}

} // namespace

bool isAcceptanceIncludable(Procedure procedure)
{
    return std::find(kAcceptanceIncludable.begin(), kAcceptanceIncludable.end(), procedure)
           != kAcceptanceIncludable.end();
}

std::string acceptanceIncludableNames()
{
    std::string names;
    for (Procedure procedure : kAcceptanceIncludable)
        names += (names.empty() ? "" : ", ") + procedureName(procedure);
    return names;
}

void validateAcceptanceInclude(const std::vector<Procedure> &include, const std::string &source)
{
    for (std::size_t i = 0; i < include.size(); ++i)
        if (const std::string why = refusal(include, i); !why.empty())
            refuse(source, i, why);
}

std::vector<Procedure> acceptanceIncludeFromNames(const std::vector<std::string> &names, const std::string &source)
{
    std::vector<Procedure> include;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::optional<Procedure> procedure = procedureFromName(names[i]);
        if (!procedure)
            refuse(source, i, "\"" + names[i] + "\" (no such procedure)");
        include.push_back(*procedure);
    }
    validateAcceptanceInclude(include, source);
    return include;
}

} // namespace starbench
