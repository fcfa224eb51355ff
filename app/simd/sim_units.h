#pragma once

#include "hal/modbus/modbus_server.h"
#include "hal/modbus/register_map.h"
#include "hal/sim/sim_config.h"
#include "hal/sim/sim_world.h"

#include <memory>

namespace starbench::simd {

// The simulated world starbench-simd serves, rebuilt from its configuration on reset.
class SimdWorld {
public:
    explicit SimdWorld(const hal::sim::SimConfig &config)
        : config_(config), world_(std::make_shared<hal::sim::SimWorld>(config))
    {
    }
    hal::sim::SimWorld &world() { return *world_; }
    // The world itself, for the devices that outlive a request (the star sensor's server
    // keeps it while a capture runs, even across a reset).
    std::shared_ptr<hal::sim::SimWorld> shared() const { return world_; }
    const hal::sim::SimConfig &config() const { return config_; }
    void reset() { world_ = std::make_shared<hal::sim::SimWorld>(config_); }

private:
    hal::sim::SimConfig config_;
    std::shared_ptr<hal::sim::SimWorld> world_;
};

// A simulated instrument served as one Modbus unit, laid out by its register map.
class SimUnit : public hal::modbus::ServedUnit {
public:
    SimUnit(const hal::modbus::RegisterMap &map, SimdWorld &world) : map_(map), world_(world), bank_(map) {}
    hal::modbus::RegisterBank &bank() override { return bank_; }
    // Back to the state of a fresh world (call after SimdWorld::reset).
    virtual void reset() = 0;

protected:
    // Whether every register of a holding write belongs to a holding quantity of the map.
    bool writesOnlyQuantities(const hal::modbus::WriteRequest &request) const;
    // Whether a write touched quantity `name`.
    bool touches(const hal::modbus::WriteRequest &request, const char *name) const;
    // Stores a holding write in the bank and returns the words it replaced.
    std::vector<std::uint16_t> store(const hal::modbus::WriteRequest &request);
    void restore(const hal::modbus::WriteRequest &request, const std::vector<std::uint16_t> &old_words);

    const hal::modbus::RegisterMap map_;
    SimdWorld &world_;
    hal::modbus::RegisterBank bank_;
};

// The turntable: position, status word, fault code, heartbeat and limits from the
// world before each request; targets, jog step and motion profile written by clients;
// command coils that act on the world and read back 0. Frozen, it answers with the
// last values and ignores commands, like a controller whose firmware hung.
class TurntableUnit final : public SimUnit {
public:
    TurntableUnit(const hal::modbus::RegisterMap &map, SimdWorld &world);
    int refresh() override;
    int write(const hal::modbus::WriteRequest &request) override;
    void reset() override;
    void setFrozen(bool frozen) { frozen_ = frozen; }

private:
    int runCommand(const std::string &name);
    int faultCode(const std::string &fault_text) const;
    bool frozen_ = false;
};

// The star simulator: mode and magnitude (holding), star on (coil), lamp failure
// (discrete input), fault code and the static pattern's catalogue (input).
class StarSimulatorUnit final : public SimUnit {
public:
    StarSimulatorUnit(const hal::modbus::RegisterMap &map, SimdWorld &world);
    int refresh() override;
    int write(const hal::modbus::WriteRequest &request) override;
    void reset() override;
};

// The environment monitor: temperature, humidity and pressure (input); served with the
// chamber map, also the sensor's temperature (input) and the chamber's setpoint (holding).
class EnvironmentUnit final : public SimUnit {
public:
    EnvironmentUnit(const hal::modbus::RegisterMap &map, SimdWorld &world) : SimUnit(map, world) {}
    int refresh() override;
    int write(const hal::modbus::WriteRequest &request) override;
    void reset() override {}
};

} // namespace starbench::simd
