#pragma once

#include "core/plan/plan.h"

#include <array>
#include <string>
#include <vector>

namespace starbench {

// The procedures an acceptance plan can include after the method's four
// (parameters.acceptance.include), in the order the planner offers them. A procedure joins
// acceptance by one row here; its steps, parameters and analysis are its own.
inline constexpr std::array kAcceptanceIncludable{
    Procedure::Sensitivity,
    Procedure::Rate,
    Procedure::Thermal,
};

bool isAcceptanceIncludable(Procedure procedure);

// "sensitivity, rate, thermal": the names of kAcceptanceIncludable, for messages and the command line.
std::string acceptanceIncludableNames();

// Checks an include list with the one error shape, the path as a plan file spells it:
// "plan: parameters.acceptance.include[1]: expected one of sensitivity, each once, got
// \"hsfe\" (a part of the method, always run)". Refused: a procedure not in
// kAcceptanceIncludable (a method part, acceptance itself), and one named twice.
void validateAcceptanceInclude(const std::vector<Procedure> &include, const std::string &source = "plan");

// The include list from its names (a plan file's array, `--param acceptance.include=a,b`),
// checked as validateAcceptanceInclude does; an unknown name is refused with the same shape.
std::vector<Procedure> acceptanceIncludeFromNames(const std::vector<std::string> &names,
                                                  const std::string &source = "plan");

} // namespace starbench
