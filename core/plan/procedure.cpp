#include "core/plan/procedure_names.h"

namespace starbench {

std::string procedureName(Procedure procedure)
{
    const std::optional<std::string_view> name = kProcedureNames.findName(procedure);
    return name ? std::string(*name) : "unknown";
}

std::optional<Procedure> procedureFromName(std::string_view name)
{
    return kProcedureNames.find(name);
}

} // namespace starbench
