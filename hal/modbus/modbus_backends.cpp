#include "hal/modbus/modbus_backends.h"

#include "core/json/json_error.h"
#include "hal/files/bounded_read.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace starbench::hal::modbus {
namespace {

class RealTimeClock final : public Clock {
public:
    double nowS() const override
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void sleepFor(double duration_s) override
    {
        if (duration_s > 0.0)
            std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
    }

private:
    const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::string joined(const std::vector<std::string> &names)
{
    std::string text;
    for (const std::string &n : names)
        text += (text.empty() ? "" : ", ") + n;
    return text;
}

// Soft limits belong to a turntable's entry only.
DeviceEntry withoutLimits(DeviceEntry entry, const std::string &source)
{
    if (entry.limits)
        throw json::JsonFieldError(source, "limits", "no limits (only a turntable has soft limits)", "limits");
    return entry;
}

} // namespace

std::vector<std::string> shippedRegisterMaps()
{
    std::vector<std::string> names;
    for (const QFileInfo &f : QDir(QStringLiteral(":/registermaps")).entryInfoList({QStringLiteral("*.json")}, QDir::Files))
        names.push_back(f.completeBaseName().toStdString());
    return names;
}

RegisterMap loadRegisterMap(const std::string &name_or_path)
{
    const QString name = QString::fromStdString(name_or_path);
    const bool is_path = name.contains(QLatin1Char('/')) || name.endsWith(QLatin1String(".json"));
    if (is_path) {
        try {
            return parseRegisterMap(files::readBoundedFile(name_or_path, "register map"), name_or_path);
        } catch (const files::FileReadError &e) {
            throw std::invalid_argument(e.what());
        }
    }
    QFile file(QStringLiteral(":/registermaps/%1.json").arg(name));
    if (!file.open(QIODevice::ReadOnly)) {
        throw std::invalid_argument("unknown register map \"" + name_or_path + "\" (shipped: "
                                    + joined(shippedRegisterMaps()) + "; or give the path of a JSON file)");
    }
    return parseRegisterMap(file.readAll().toStdString(), name_or_path + ".json");
}

std::unique_ptr<ModbusTurntable> makeModbusTurntable(const LinkConfig &link, const RegisterMap &map,
                                                     std::optional<ModbusTurntable::BenchLimits> bench_limits)
{
    return std::make_unique<ModbusTurntable>(link, map, std::move(bench_limits));
}

std::unique_ptr<ModbusStarSimulator> makeModbusStarSimulator(const LinkConfig &link, const RegisterMap &map)
{
    return std::make_unique<ModbusStarSimulator>(link, map);
}

std::unique_ptr<ModbusEnvironmentMonitor> makeModbusEnvironmentMonitor(const LinkConfig &link, const RegisterMap &map,
                                                                       std::shared_ptr<Clock> clock)
{
    return std::make_unique<ModbusEnvironmentMonitor>(link, map, std::move(clock));
}

std::unique_ptr<ModbusTurntable> makeModbusTurntable(const QJsonObject &entry, const std::string &source)
{
    const DeviceEntry d = parseDeviceEntry(entry, source);
    std::optional<ModbusTurntable::BenchLimits> bench_limits;
    if (d.limits)
        bench_limits = ModbusTurntable::BenchLimits{*d.limits, source, "limits"};
    return makeModbusTurntable(d.link, loadRegisterMap(d.register_map), bench_limits);
}

std::unique_ptr<ModbusStarSimulator> makeModbusStarSimulator(const QJsonObject &entry, const std::string &source)
{
    const DeviceEntry d = withoutLimits(parseDeviceEntry(entry, source), source);
    return makeModbusStarSimulator(d.link, loadRegisterMap(d.register_map));
}

std::unique_ptr<ModbusEnvironmentMonitor> makeModbusEnvironmentMonitor(const QJsonObject &entry,
                                                                       const std::string &source,
                                                                       std::shared_ptr<Clock> clock)
{
    const DeviceEntry d = withoutLimits(parseDeviceEntry(entry, source), source);
    return makeModbusEnvironmentMonitor(d.link, loadRegisterMap(d.register_map), std::move(clock));
}

std::shared_ptr<Clock> makeRealTimeClock() { return std::make_shared<RealTimeClock>(); }

} // namespace starbench::hal::modbus
