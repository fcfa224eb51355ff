#pragma once

#include "core/json/enum_names.h"
#include "core/run/runner.h"

namespace starbench {

// The names of the run's policies: the one table the run options' JSON and
// `starbench run --lab-policy / --on-failure` read, and outOfRangePolicyName and
// stepFailurePolicyName write.
inline constexpr json::EnumNames<OutOfRangePolicy, 2> kOutOfRangePolicyNames{{{
    {OutOfRangePolicy::Warn, "warn"},
    {OutOfRangePolicy::Pause, "pause"},
}}};

inline constexpr json::EnumNames<StepFailurePolicy, 3> kStepFailurePolicyNames{{{
    {StepFailurePolicy::Skip, "skip"},
    {StepFailurePolicy::Pause, "pause"},
    {StepFailurePolicy::Abort, "abort"},
}}};

} // namespace starbench
