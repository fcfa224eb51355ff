// The runner while a thermal part sets the chamber.
// The lab's temperature limits: an acceptance-like plan of a te-single step, two thermal
// plateaus and an lsfe step, in a lab at 26 C (above the default 23 C). The thermal steps'
// readings are judged on their humidity only; the steps before and after them on the
// temperature as well, the one after in the chamber where the profile left it.
// A sensor without a temperature of its own: the chamber's probe on it stands in.
// The settle wait: a pause or an abort asked for during it is answered within a slice of
// the wait (kThermalSettleSliceS), not at the next temperature sample 10 s later.
#include "memory_session.h"
#include "run_test_support.h"

#include "core/run/runner.h"
#include "core/run/thermal_settle.h"
#include "hal/sim/sim_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace starbench {
namespace {

using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::SimRig;

constexpr double kLabC = 26.0;

hal::sim::SimConfig warmLab()
{
    hal::sim::SimConfig c = hal::sim::idealConfig();
    c.environment.lab_temperature_c = kLabC;
    c.environment.chamber_time_constant_s = 300.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

PlanStep thermalStep(int index, double setpoint_c, int plateau, const hal::sim::SimConfig &config)
{
    PlanStep step = testing_support::starStep(index, 1024.0, 1024.0, 3, config);
    step.part = Procedure::Thermal;
    step.chamber_setpoint_c = setpoint_c;
    step.plateau = plateau;
    return step;
}

// te-single, thermal at 20 then 25 C, lsfe: the parts of an acceptance run in their order.
Plan chamberPlan(const hal::sim::SimConfig &config)
{
    PlanStep before = testing_support::starStep(0, 600.0, 600.0, 3, config);
    PlanStep after = testing_support::starStep(3, 1400.0, 1400.0, 3, config);
    after.part = Procedure::Lsfe;
    Plan plan = testing_support::planOf({before, thermalStep(1, 20.0, 0, config), thermalStep(2, 25.0, 1, config), after},
                                        Procedure::Acceptance);
    plan.parameters.thermal.settle_hold_s = 60.0;
    return plan;
}

int outOfRangeEventsAt(const RunEvents &events, int step_index, const std::string &text)
{
    const std::vector<RunEvent> of = events.of(RunEventKind::LabOutOfRange);
    return static_cast<int>(std::count_if(of.begin(), of.end(), [&](const RunEvent &e) {
        return e.step_index == step_index && e.record.text.find(text) != std::string::npos;
    }));
}

TEST(RunnerChamberLab, theTemperatureLimitsStandAsideDuringTheThermalPartOnly)
{
    const hal::sim::SimConfig config = warmLab();
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.environment_period_s = 0.5;  // a reading within each short step as well
    RunEvents events;
    Runner runner(chamberPlan(config), rig.devices(), session, options, events.recording());
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    ASSERT_EQ(summary.steps_done, 4);

    // Before the profile: the lab at 26 C is out of range.
    const std::vector<EnvironmentRecord> before = session.step(0).environment;
    ASSERT_FALSE(before.empty());
    for (const EnvironmentRecord &r : before) {
        EXPECT_NEAR(r.temperature_c, kLabC, 1e-9);
        EXPECT_FALSE(r.in_range);
    }
    EXPECT_GE(outOfRangeEventsAt(events, 0, "lab temperature 26.0 °C above the maximum 23.0 °C"), 1);

    // During it: the chamber's air from 26 C down to 20 C and up to 25 C, every reading
    // in range, and no warning; some of them above the lab's maximum.
    int above_maximum = 0;
    for (int index : {1, 2}) {
        const std::vector<EnvironmentRecord> during = session.step(index).environment;
        ASSERT_GE(during.size(), 3u) << index;
        for (const EnvironmentRecord &r : during) {
            EXPECT_TRUE(r.in_range) << "step " << index << " at " << r.temperature_c << " degC";
            above_maximum += r.temperature_c > options.lab.temperature_max_c ? 1 : 0;
        }
        EXPECT_EQ(outOfRangeEventsAt(events, index, ""), 0) << index;
    }
    EXPECT_GE(above_maximum, 2);
    EXPECT_GT(session.step(1).environment.front().temperature_c, 25.0) << "the air leaving the lab's 26 C";
    EXPECT_NEAR(session.step(2).environment.back().temperature_c, 25.0, kChamberAtSetpointC);

    // After it: the chamber holds 25 C, which the lab's limits judge again.
    const std::vector<EnvironmentRecord> after = session.step(3).environment;
    ASSERT_FALSE(after.empty());
    for (const EnvironmentRecord &r : after) {
        EXPECT_NEAR(r.temperature_c, 25.0, kChamberAtSetpointC);
        EXPECT_FALSE(r.in_range);
    }
    EXPECT_GE(outOfRangeEventsAt(events, 3, "above the maximum 23.0 °C"), 1);
    EXPECT_EQ(rig.bench.environment->setpointC(), 25.0);
}

// The humidity stays judged during the thermal part, and its warning names the humidity
// alone: the temperature, not judged there, is not called out of range.
TEST(RunnerChamberLab, theHumidityIsJudgedDuringTheThermalPartAndNamedAlone)
{
    const hal::sim::SimConfig config = warmLab();
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.environment_period_s = 0.5;
    options.lab.humidity_max_pct = 45.0;  // the simulated lab's 50 %RH is above it
    RunEvents events;
    Runner runner(chamberPlan(config), rig.devices(), session, options, events.recording());
    ASSERT_EQ(runner.run().state, RunState::Finished);
    for (int index : {1, 2}) {
        for (const EnvironmentRecord &r : session.step(index).environment)
            EXPECT_FALSE(r.in_range) << index;
        EXPECT_GE(outOfRangeEventsAt(events, index, "relative humidity 50.0 % above the maximum 45.0 %"), 1) << index;
        EXPECT_EQ(outOfRangeEventsAt(events, index, "lab temperature"), 0) << index;
    }
    EXPECT_GE(outOfRangeEventsAt(events, 0, "lab temperature 26.0 °C above the maximum 23.0 °C; relative humidity"), 1);
}

// A star sensor that reports no temperature of its own (NaN), the simulated one otherwise.
class SensorWithoutTemperature final : public hal::StarSensor {
public:
    explicit SensorWithoutTemperature(hal::StarSensor &sensor) : sensor_(sensor) {}
    hal::SensorInfo info() const override { return sensor_.info(); }
    void setExposure(double exposure_ms) override { sensor_.setExposure(exposure_ms); }
    double exposureMs() const override { return sensor_.exposureMs(); }
    void setGain(double gain_e_per_adu) override { sensor_.setGain(gain_e_per_adu); }
    double gainEPerAdu() const override { return sensor_.gainEPerAdu(); }
    hal::Frame captureFull() override { return sensor_.captureFull(); }
    hal::Frame captureWindow(const hal::PixelWindow &window) override { return sensor_.captureWindow(window); }
    double temperatureC() const override { return std::numeric_limits<double>::quiet_NaN(); }
    void setAttitudeRate(double rate_hz) override { sensor_.setAttitudeRate(rate_hz); }
    double attitudeRateHz() const override { return sensor_.attitudeRateHz(); }
    hal::AttitudeSample nextAttitude() override { return sensor_.nextAttitude(); }

private:
    hal::StarSensor &sensor_;
};

// The simulated chamber with a probe on the sensor's mount, as the Modbus chamber's
// sensor_temperature register serves it: the world's sensor temperature.
class ChamberWithProbe final : public hal::EnvironmentMonitor {
public:
    ChamberWithProbe(hal::EnvironmentMonitor &chamber, const hal::sim::SimWorld &world) : chamber_(chamber), world_(world) {}
    hal::EnvironmentReading read() override
    {
        hal::EnvironmentReading r = chamber_.read();
        r.sensor_temperature_c = world_.sensorTemperatureC();
        return r;
    }
    bool hasSetpoint() const override { return chamber_.hasSetpoint(); }
    void setSetpointC(double setpoint_c) override { chamber_.setSetpointC(setpoint_c); }
    std::optional<double> setpointC() const override { return chamber_.setpointC(); }
    std::optional<hal::ChamberRange> chamberRange() const override { return chamber_.chamberRange(); }

private:
    hal::EnvironmentMonitor &chamber_;
    const hal::sim::SimWorld &world_;
};

// A sensor without a temperature of its own: the chamber's probe on it stands in, in the
// records the analysis reads and in the settle wait (which settles at the plateau's
// sensor temperature, 2 C above the air, not at the air's).
TEST(RunnerChamberLab, theChambersProbeStandsInForASensorWithoutATemperature)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    SensorWithoutTemperature sensor(*rig.bench.star_sensor);
    ChamberWithProbe chamber(*rig.bench.environment, *rig.world);
    RunDevices devices = rig.devices();
    const RunDevices probed{devices.turntable, devices.star_simulator, sensor, chamber, devices.clock};
    MemorySession session;
    RunEvents events;
    Plan plan = testing_support::planOf({thermalStep(0, 30.0, 0, config)}, Procedure::Thermal);
    plan.parameters.thermal.settle_rate_c_per_min = 0.01;
    Runner runner(plan, probed, session, {}, events.recording());
    ASSERT_EQ(runner.run().state, RunState::Finished);
    const std::vector<EnvironmentRecord> readings = session.step(0).environment;
    ASSERT_FALSE(readings.empty());
    for (const EnvironmentRecord &r : readings)
        EXPECT_TRUE(std::isfinite(r.sensor_temperature_c));
    EXPECT_NEAR(readings.back().sensor_temperature_c, 32.0, 0.15);
    ASSERT_EQ(events.count(RunEventKind::ChamberSettled), 1);
    const std::string settled = events.of(RunEventKind::ChamberSettled).front().record.text;
    EXPECT_NE(settled.find("settled at 31.9"), std::string::npos) << settled;

    // Without the probe the air stands in, and the records carry no sensor temperature.
    SimRig plain(config);
    SensorWithoutTemperature bare(*plain.bench.star_sensor);
    RunDevices plain_devices = plain.devices();
    const RunDevices unprobed{plain_devices.turntable, plain_devices.star_simulator, bare, plain_devices.environment,
                              plain_devices.clock};
    MemorySession plain_session;
    RunEvents plain_events;
    Runner plain_runner(plan, unprobed, plain_session, {}, plain_events.recording());
    ASSERT_EQ(plain_runner.run().state, RunState::Finished);
    for (const EnvironmentRecord &r : plain_session.step(0).environment)
        EXPECT_TRUE(std::isnan(r.sensor_temperature_c));
    ASSERT_EQ(plain_events.count(RunEventKind::ChamberSettled), 1);
    const std::string air = plain_events.of(RunEventKind::ChamberSettled).front().record.text;
    EXPECT_NE(air.find("settled at 29.9"), std::string::npos) << air;
}

// The bench's clock, asking the run for a pause or an abort once `after_s` of bench time
// have passed since it was armed: inside the settle wait of a plan whose only step is a
// plateau far from the lab's temperature.
class RequestingClock : public hal::Clock {
public:
    explicit RequestingClock(hal::Clock &clock) : clock_(clock) {}
    double nowS() const override { return clock_.nowS(); }
    void sleepFor(double duration_s) override
    {
        clock_.sleepFor(duration_s);
        if (request && clock_.nowS() >= requested_at_s) {
            request();
            request = nullptr;
        }
    }
    std::function<void()> request;
    double requested_at_s = 0.0;

private:
    hal::Clock &clock_;
};

Plan onePlateau(const hal::sim::SimConfig &config)
{
    Plan plan = testing_support::planOf({thermalStep(0, 40.0, 0, config)}, Procedure::Thermal);
    plan.parameters.thermal.settle_hold_s = 60.0;
    return plan;
}

TEST(RunnerChamberWait, anAbortDuringTheSettleWaitIsAnsweredWithinASlice)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    RequestingClock clock(*rig.bench.clock);
    RunDevices devices = rig.devices();
    const RunDevices requesting{devices.turntable, devices.star_simulator, devices.star_sensor, devices.environment, clock};
    MemorySession session;
    RunEvents events;
    Runner runner(onePlateau(config), requesting, session, {}, events.recording());
    // Between two samples of the wait (10 s apart, from its start after the setpoint).
    clock.requested_at_s = clock.nowS() + 1234.1;
    clock.request = [&] { runner.control().requestAbort(); };
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Aborted) << summary.message;
    EXPECT_EQ(events.count(RunEventKind::ChamberSettled), 0);
    const std::vector<RunEvent> interrupted = events.of(RunEventKind::StepInterrupted);
    ASSERT_EQ(interrupted.size(), 1u);
    EXPECT_GE(interrupted.front().record.timestamp_s, clock.requested_at_s);
    EXPECT_LE(interrupted.front().record.timestamp_s, clock.requested_at_s + kThermalSettleSliceS + 1e-9);
    EXPECT_TRUE(session.committedStepIndices().empty());
}

TEST(RunnerChamberWait, aPauseDuringTheSettleWaitIsAnsweredWithinASliceAndTheWaitGoesOn)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    RequestingClock clock(*rig.bench.clock);
    RunDevices devices = rig.devices();
    const RunDevices requesting{devices.turntable, devices.star_simulator, devices.star_sensor, devices.environment, clock};
    MemorySession session;
    RunEvents events;
    Runner *running = nullptr;
    // Resumed as soon as the run says it is paused (before it waits: the wait then returns).
    RunObserver observer;
    observer.event = [&](const RunEvent &e) {
        if (e.kind == RunEventKind::Paused)
            running->control().resume();
    };
    Runner runner(onePlateau(config), requesting, session, {}, events.recording(observer));
    running = &runner;
    clock.requested_at_s = clock.nowS() + 1234.1;
    clock.request = [&] { runner.control().requestPause(); };
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    const std::vector<RunEvent> paused = events.of(RunEventKind::Paused);
    ASSERT_EQ(paused.size(), 1u);
    EXPECT_GE(paused.front().record.timestamp_s, clock.requested_at_s);
    EXPECT_LE(paused.front().record.timestamp_s, clock.requested_at_s + kThermalSettleSliceS + 1e-9);
    EXPECT_EQ(events.count(RunEventKind::Continued), 1);
    ASSERT_EQ(events.count(RunEventKind::ChamberSettled), 1);
    EXPECT_GT(events.of(RunEventKind::ChamberSettled).front().record.timestamp_s, clock.requested_at_s + 600.0)
        << "the plateau settles long after the pause, the wait going on";
    EXPECT_EQ(session.committedStepIndices(), std::vector<int>{0});
}

} // namespace
} // namespace starbench
