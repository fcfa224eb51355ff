#pragma once

#include "core/json/enum_names.h"
#include "core/plan/plan.h"

namespace starbench {

// The names of the procedures in plans, sessions and on the command line: the one table
// procedureName, procedureFromName, the plan reader and `starbench run` / `plan` read.
inline constexpr json::EnumNames<Procedure, 8> kProcedureNames{{{
    {Procedure::TeStatic, "te-static"},
    {Procedure::TeSingle, "te-single"},
    {Procedure::Hsfe, "hsfe"},
    {Procedure::Lsfe, "lsfe"},
    {Procedure::Acceptance, "acceptance"},
    {Procedure::Sensitivity, "sensitivity"},
    {Procedure::Rate, "rate"},
    {Procedure::Thermal, "thermal"},
}}};

// The axes of a rate step (rateAxisName).
inline constexpr json::EnumNames<RateAxis, 3> kRateAxisNames{{{
    {RateAxis::Azimuth, "azimuth"},
    {RateAxis::Tilt, "tilt"},
    {RateAxis::Both, "both"},
}}};

// The step kinds as a plan file writes them (stepKindName, stepKindFromName).
inline constexpr json::EnumNames<StepKind, 2> kStepKindNames{{{
    {StepKind::AttitudeSeries, "attitude-series"},
    {StepKind::StarCaptures, "star-captures"},
}}};

} // namespace starbench
