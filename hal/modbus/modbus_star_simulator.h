#pragma once

#include "hal/api/star_simulator.h"
#include "hal/modbus/link_config.h"
#include "hal/modbus/modbus_link.h"
#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <chrono>
#include <memory>
#include <mutex>

namespace starbench::hal::modbus {

// A star simulator behind a Modbus register map (device "star_simulator"): mode,
// magnitude and lamp polled into a cache, settings written through the link's I/O
// thread, the static pattern's catalogue read once at open.
// Threading: every method may be called from any thread.
class ModbusStarSimulator final : public StarSimulator {
public:
    // Opens the link and reads the catalogue. Throws DeviceFault when the device cannot
    // be reached or refuses, std::invalid_argument for a map of another device kind.
    ModbusStarSimulator(const LinkConfig &link, RegisterMap map);
    ~ModbusStarSimulator() override;

    void setMode(StarSimulatorMode mode) override;
    StarSimulatorMode mode() const override;
    std::vector<CatalogueStar> catalogue() const override;
    void setStarOn(bool on) override;
    bool isStarOn() const override;
    void setMagnitude(double magnitude) override;
    double magnitude() const override;
    // The magnitude quantity's min .. max in the register map, when the map states both.
    std::optional<MagnitudeRange> magnitudeRange() const override;

    LinkState linkState() const { return link_->state(); }
    LinkHealth linkHealth() const { return link_->health(); }

private:
    struct State {
        StarSimulatorMode mode = StarSimulatorMode::SingleStar;
        bool star_on = false;
        bool lamp_failure = false;
        double magnitude = 0.0;
    };
    void poll(ModbusTransport &transport);
    void readCatalogue(ModbusTransport &transport);
    State usableState() const;
    void write(const std::string &what, std::function<void(ModbusTransport &)> request);

    RegisterMap map_;
    std::vector<ReadBlock> poll_blocks_;
    mutable std::mutex mutex_;
    State cache_;
    std::chrono::steady_clock::time_point read_at_{};
    std::vector<CatalogueStar> catalogue_;
    std::unique_ptr<ModbusLink> link_;  // last: its I/O thread stops before the rest goes
};

} // namespace starbench::hal::modbus
