#pragma once

#include "hal/api/clock.h"
#include "hal/modbus/link_config.h"
#include "hal/modbus/modbus_environment_monitor.h"
#include "hal/modbus/modbus_star_simulator.h"
#include "hal/modbus/modbus_turntable.h"
#include "hal/modbus/register_map.h"

#include <QJsonObject>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal::modbus {

// The register maps that come with StarBench (resources/registermaps, compiled in):
// "turntable-sim", "star-simulator-sim", "environment-sim".
std::vector<std::string> shippedRegisterMaps();

// A shipped map by name, or a map file by path (anything with a '/' or ending in .json).
// Throws std::invalid_argument naming the map, the file or the field that is wrong.
RegisterMap loadRegisterMap(const std::string &name_or_path);

// The backends, from a link and a map. Each opens its link before it returns and throws
// DeviceFault when the device cannot be reached (the text names the device, its
// address and the reason), std::invalid_argument for a map of another device kind.
// A turntable takes the optional soft limits of its bench (ModbusTurntable::BenchLimits).
std::unique_ptr<ModbusTurntable> makeModbusTurntable(const LinkConfig &link, const RegisterMap &map,
                                                     std::optional<ModbusTurntable::BenchLimits> bench_limits = {});
std::unique_ptr<ModbusStarSimulator> makeModbusStarSimulator(const LinkConfig &link, const RegisterMap &map);
std::unique_ptr<ModbusEnvironmentMonitor> makeModbusEnvironmentMonitor(const LinkConfig &link, const RegisterMap &map,
                                                                       std::shared_ptr<Clock> clock);

// The same from a bench configuration entry such as {"backend":"modbus-tcp",
// "address":"127.0.0.1","port":1502,"unit_id":1,"register_map":"turntable-sim"};
// `source` names the entry in messages ("bench.json: turntable").
std::unique_ptr<ModbusTurntable> makeModbusTurntable(const QJsonObject &entry, const std::string &source);
std::unique_ptr<ModbusStarSimulator> makeModbusStarSimulator(const QJsonObject &entry, const std::string &source);
std::unique_ptr<ModbusEnvironmentMonitor> makeModbusEnvironmentMonitor(const QJsonObject &entry,
                                                                       const std::string &source,
                                                                       std::shared_ptr<Clock> clock);

// The wall clock of a real bench, in seconds since it was made (steady: never jumps).
std::shared_ptr<Clock> makeRealTimeClock();

} // namespace starbench::hal::modbus
