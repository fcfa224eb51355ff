#pragma once

#include "hal/api/clock.h"
#include "hal/api/environment_monitor.h"
#include "hal/api/star_sensor.h"
#include "hal/api/star_simulator.h"
#include "hal/api/turntable.h"
#include "hal/sim/sim_world.h"

#include <memory>

namespace starbench::hal::sim {

// The simulated devices: thin adapters from each HAL interface onto the shared SimWorld.

class SimTurntable final : public Turntable {
public:
    explicit SimTurntable(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
    void moveTo(const TurntablePosition &target) override { world_->moveTable(target); }
    void jog(TurntableAxis axis, double delta_deg) override { world_->jogTable(axis, delta_deg); }
    void stop() override { world_->stopTable(); }
    void emergencyStop() override { world_->emergencyStopTable(); }
    void clearFault() override { world_->clearTableFault(); }
    void home() override { world_->homeTable(); }
    void setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2) override
    {
        world_->setTableMotionProfile(max_speed_deg_s, acceleration_deg_s2);
    }
    TurntableStatus status() const override { return world_->tableStatus(); }
    TurntableLimits limits() const override { return world_->config().turntable.limits; }
    bool waitUntilStopped(std::chrono::milliseconds timeout) override;
    std::optional<TurntablePosition> latchedPosition(double exposure_mid_s, double tolerance_s) const override
    {
        return world_->latchedTablePosition(exposure_mid_s, tolerance_s);
    }

private:
    std::shared_ptr<SimWorld> world_;
};

class SimStarSimulator final : public StarSimulator {
public:
    explicit SimStarSimulator(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
    void setMode(StarSimulatorMode mode) override { world_->setStarSimulatorMode(mode); }
    StarSimulatorMode mode() const override { return world_->starSimulatorMode(); }
    std::vector<CatalogueStar> catalogue() const override { return world_->catalogue(); }
    void setStarOn(bool on) override { world_->setStarOn(on); }
    bool isStarOn() const override { return world_->starOn(); }
    void setMagnitude(double magnitude) override { world_->setStarMagnitude(magnitude); }
    double magnitude() const override { return world_->starMagnitude(); }
    std::optional<MagnitudeRange> magnitudeRange() const override { return world_->starMagnitudeRange(); }

private:
    std::shared_ptr<SimWorld> world_;
};

class SimStarSensor final : public StarSensor {
public:
    explicit SimStarSensor(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
    SensorInfo info() const override;
    void setExposure(double exposure_ms) override { world_->setExposureMs(exposure_ms); }
    double exposureMs() const override { return world_->exposureMs(); }
    void setGain(double gain_e_per_adu) override { world_->setGainEPerAdu(gain_e_per_adu); }
    double gainEPerAdu() const override { return world_->gainEPerAdu(); }
    Frame captureFull() override;
    Frame captureWindow(const PixelWindow &window) override;
    double temperatureC() const override { return world_->sensorTemperatureC(); }
    void setAttitudeRate(double rate_hz) override { world_->setAttitudeRateHz(rate_hz); }
    double attitudeRateHz() const override { return world_->attitudeRateHz(); }
    AttitudeSample nextAttitude() override { return world_->nextAttitude(); }

    // The truth behind the last capture (simulation only).
    const CaptureTruth &lastTruth() const { return last_truth_; }

private:
    std::shared_ptr<SimWorld> world_;
    CaptureTruth last_truth_;
};

class SimClockDevice final : public Clock {
public:
    explicit SimClockDevice(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
    double nowS() const override { return world_->nowS(); }
    void sleepFor(double duration_s) override { world_->passTime(duration_s); }

private:
    std::shared_ptr<SimWorld> world_;
};

class SimEnvironmentMonitor final : public EnvironmentMonitor {
public:
    explicit SimEnvironmentMonitor(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
    EnvironmentReading read() override { return world_->environment(); }
    // The simulated lab is a chamber (EnvironmentConfig): it takes a setpoint.
    bool hasSetpoint() const override { return true; }
    void setSetpointC(double setpoint_c) override { world_->setChamberSetpointC(setpoint_c); }
    std::optional<double> setpointC() const override { return world_->chamberSetpointC(); }
    std::optional<ChamberRange> chamberRange() const override { return world_->chamberRange(); }

private:
    std::shared_ptr<SimWorld> world_;
};

} // namespace starbench::hal::sim
