#pragma once

#include "core/json/enum_names.h"
#include "hal/camera/genicam_config.h"

namespace starbench::hal {

// The trigger modes by the names a bench file gives them (docs/CAMERA.md): the one table
// genicamTriggerFromName, genicamTriggerName and the bench reader read.
inline constexpr json::EnumNames<GenicamTrigger, 3> kGenicamTriggerNames{{{
    {GenicamTrigger::FreeRun, "free-run"},
    {GenicamTrigger::Software, "software"},
    {GenicamTrigger::Hardware, "hardware"},
}}};

// The gain scales of conversion_gain.gain_scale.
inline constexpr json::EnumNames<GenicamGainScale, 2> kGenicamGainScaleNames{{{
    {GenicamGainScale::Db, "db"},
    {GenicamGainScale::Linear, "linear"},
}}};

} // namespace starbench::hal
