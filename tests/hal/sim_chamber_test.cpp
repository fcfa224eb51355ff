// The simulated thermal chamber: its air approaches the setpoint with a first-order
// response, the sensor follows the air through its own lag, the focal plane shifts with the
// sensor's temperature (and by the hysteresis on the down leg), and a setpoint outside the
// chamber's range is refused.
#include "hal/api/device_fault.h"
#include "hal/sim/chamber_response.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_world.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

TEST(ChamberResponse, airIsAFirstOrderStepAndTheSensorLagsIt)
{
    ChamberResponse chamber(20.0, 300.0, 600.0);
    EXPECT_FALSE(chamber.setpoint());
    EXPECT_DOUBLE_EQ(chamber.airC(1000.0), 20.0);
    chamber.setSetpoint(30.0, 100.0);
    EXPECT_DOUBLE_EQ(chamber.airC(100.0), 20.0);
    EXPECT_NEAR(chamber.airC(400.0), 30.0 - 10.0 * std::exp(-1.0), 1e-9);
    // Two first-order lags in cascade, from rest: 1 - (a e^-t/a - s e^-t/s) / (a - s).
    const double t = 900.0;
    const double expected = 30.0 - 10.0 * (300.0 * std::exp(-t / 300.0) - 600.0 * std::exp(-t / 600.0)) / (300.0 - 600.0);
    EXPECT_NEAR(chamber.sensorC(100.0 + t), expected, 1e-9);
    EXPECT_LT(chamber.sensorC(100.0 + t), chamber.airC(100.0 + t));
    EXPECT_NEAR(chamber.sensorC(100.0 + 2e4), 30.0, 1e-9);
    EXPECT_FALSE(chamber.cooling());
}

TEST(ChamberResponse, equalTimeConstantsTakeTheLimitAndAStepDownIsCooling)
{
    ChamberResponse same(20.0, 400.0, 400.0);
    same.setSetpoint(40.0, 0.0);
    EXPECT_NEAR(same.sensorC(400.0), 40.0 - 20.0 * 2.0 * std::exp(-1.0), 1e-9);
    // A nearly equal pair agrees with the limit.
    ChamberResponse near(20.0, 400.0, 400.001);
    near.setSetpoint(40.0, 0.0);
    EXPECT_NEAR(near.sensorC(400.0), same.sensorC(400.0), 1e-4);
    same.setSetpoint(30.0, 1e5);
    EXPECT_TRUE(same.cooling());
    EXPECT_NEAR(same.airC(1e5), 40.0, 1e-9);
    same.setSetpoint(35.0, 2e5);
    EXPECT_FALSE(same.cooling());
}

SimConfig chamberBench()
{
    SimConfig c;
    c.clock = ClockMode::Virtual;
    c.environment.lab_temperature_c = 20.0;
    c.environment.temperature_drift_c = 0.0;
    c.environment.sensor_above_lab_c = 0.0;
    c.environment.chamber_time_constant_s = 200.0;
    c.environment.sensor_time_constant_s = 100.0;
    c.environment.chamber_min_c = -20.0;
    c.environment.chamber_max_c = 60.0;
    return c;
}

TEST(SimChamber, theEnvironmentDeviceTakesASetpointAndItsAirFollows)
{
    Bench bench = makeSimulatedBench(chamberBench());
    ASSERT_TRUE(bench.environment->hasSetpoint());
    EXPECT_FALSE(bench.environment->setpointC());
    bench.environment->setSetpointC(40.0);
    EXPECT_EQ(bench.environment->setpointC(), 40.0);
    const double start_s = bench.clock->nowS();
    bench.clock->sleepFor(200.0);
    const double air_c = bench.environment->read().temperature_c;
    EXPECT_NEAR(air_c, 40.0 - 20.0 * std::exp(-(bench.clock->nowS() - start_s) / 200.0), 1e-6);
    EXPECT_LT(bench.star_sensor->temperatureC(), air_c);
    bench.clock->sleepFor(5000.0);
    EXPECT_NEAR(bench.star_sensor->temperatureC(), 40.0, 1e-6);
}

TEST(SimChamber, aSetpointOutsideTheRangeIsRefusedNamingTheRange)
{
    Bench bench = makeSimulatedBench(chamberBench());
    try {
        bench.environment->setSetpointC(75.0);
        FAIL() << "a setpoint of 75 C was taken by a chamber of -20 .. 60 C";
    } catch (const DeviceFault &fault) {
        EXPECT_NE(std::string(fault.what()).find("outside its range"), std::string::npos) << fault.what();
        EXPECT_NE(std::string(fault.what()).find("60"), std::string::npos) << fault.what();
    }
    EXPECT_FALSE(bench.environment->setpointC());
}

// The star's truth pixel moves by the thermal coefficient per degree, plus the hysteresis
// once the chamber steps down.
TEST(SimChamber, theFocalPlaneShiftsWithTheSensorTemperatureAndHysteresisOnTheDownLeg)
{
    SimConfig c = chamberBench();
    c.optics.thermal_shift_x_px_per_c = 0.05;
    c.optics.thermal_shift_y_px_per_c = -0.02;
    c.optics.thermal_reference_c = 20.0;
    c.optics.thermal_hysteresis_x_px = 0.3;
    c.optics.thermal_hysteresis_y_px = -0.1;
    c.turntable.jitter_rms_arcsec = 0.0;  // the table still: only the focal plane moves the star
    c.turntable.wander_rms_arcsec = 0.0;
    auto world = std::make_shared<SimWorld>(c);
    world->setStarOn(true);
    const auto truthAt = [&] {
        CaptureTruth truth;
        world->expose({0, 0, c.optics.width_px, c.optics.height_px}, &truth);
        EXPECT_TRUE(truth.star_visible);
        return std::array<double, 3>{truth.star_x_px, truth.star_y_px, world->sensorTemperatureC()};
    };
    const auto base = truthAt();
    world->setChamberSetpointC(40.0);
    world->passTime(1e4);
    const auto warm = truthAt();
    EXPECT_NEAR(warm[0] - base[0], 0.05 * (warm[2] - base[2]), 1e-6);
    EXPECT_NEAR(warm[1] - base[1], -0.02 * (warm[2] - base[2]), 1e-6);
    world->setChamberSetpointC(20.0);
    world->passTime(1e4);
    const auto back = truthAt();
    EXPECT_NEAR(back[2], base[2], 1e-6);
    EXPECT_NEAR(back[0] - base[0], 0.3, 1e-6);
    EXPECT_NEAR(back[1] - base[1], -0.1, 1e-6);
}

} // namespace
} // namespace starbench::hal::sim
