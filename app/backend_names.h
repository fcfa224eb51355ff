#pragma once

#include "app/bench_config.h"
#include "core/json/enum_names.h"

#include <variant>

namespace starbench::app {

// The backends by the names a bench file gives them, in DeviceBackend's order: the one
// table the bench reader, backendName and the messages read.
enum class BackendKind { Sim, ModbusTcp, ModbusRtu, Simd, Replay, Camera, Telemetry, Genicam };
inline constexpr json::EnumNames<BackendKind, 8> kBackendNames{{{
    {BackendKind::Sim, "sim"},
    {BackendKind::ModbusTcp, "modbus-tcp"},
    {BackendKind::ModbusRtu, "modbus-rtu"},
    {BackendKind::Simd, "simd"},
    {BackendKind::Replay, "replay"},
    {BackendKind::Camera, "camera"},
    {BackendKind::Telemetry, "telemetry"},
    {BackendKind::Genicam, "genicam"},
}}};
static_assert(std::variant_size_v<DeviceBackend> == kBackendNames.entries.size());

} // namespace starbench::app
