// The simulated lab: temperature, humidity and pressure drift slowly by their configured
// amplitude and period, and the sensor's temperature follows the lab's through a
// first-order lag.
#include "hal/sim/environment_drift.h"
#include "hal/sim/sim_bench.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace starbench::hal::sim {
namespace {

SimConfig driftingLab()
{
    SimConfig c;
    c.environment.lab_temperature_c = 21.0;
    c.environment.temperature_drift_c = 0.2;
    c.environment.drift_period_s = 3600.0;
    c.environment.relative_humidity_pct = 45.0;
    c.environment.humidity_drift_pct = 3.0;
    c.environment.humidity_drift_period_s = 4000.0;
    c.environment.pressure_hpa = 1000.0;
    c.environment.pressure_drift_hpa = 2.0;
    c.environment.pressure_drift_period_s = 8000.0;
    c.environment.sensor_above_lab_c = 2.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

TEST(SimEnvironment, humidityAndPressureDriftByTheirAmplitudeAndPeriod)
{
    Bench bench = makeSimulatedBench(driftingLab());
    const EnvironmentReading start = bench.environment->read();
    EXPECT_NEAR(start.relative_humidity_pct, 45.0, 1e-9);
    EXPECT_NEAR(start.pressure_hpa, 1000.0, 1e-9);
    bench.clock->sleepFor(1000.0);  // a quarter of the humidity's period, an eighth of the pressure's
    const EnvironmentReading later = bench.environment->read();
    EXPECT_NEAR(later.relative_humidity_pct, 48.0, 1e-9);
    EXPECT_NEAR(later.pressure_hpa, 1000.0 + 2.0 * std::sin(std::numbers::pi / 4.0), 1e-9);
    EXPECT_NEAR(later.timestamp_s, 1000.0, 1e-9);
    bench.clock->sleepFor(2000.0);  // three quarters
    EXPECT_NEAR(bench.environment->read().relative_humidity_pct, 42.0, 1e-9);
}

TEST(SimEnvironment, humidityStaysAPercentage)
{
    SimConfig c = driftingLab();
    c.environment.relative_humidity_pct = 99.0;
    Bench bench = makeSimulatedBench(c);
    bench.clock->sleepFor(1000.0);
    EXPECT_EQ(bench.environment->read().relative_humidity_pct, 100.0);
}

// Samples the lab and sensor temperatures every 10 s over the third hour (the start-up
// transient, e^-12, is gone) and returns the sensor's swing and its lag behind the lab's peak.
struct Follow {
    double sensor_amplitude_c;
    double lag_s;
    double mean_offset_c;
};
Follow sensorFollowing(const SimConfig &c)
{
    Bench bench = makeSimulatedBench(c);
    bench.clock->sleepFor(7200.0);
    double lab_peak = -1e9, sensor_peak = -1e9, sensor_low = 1e9;
    double lab_peak_s = 0.0, sensor_peak_s = 0.0, offset_sum = 0.0;
    const int samples = 360;
    for (int i = 0; i < samples; ++i) {
        const double t = 7200.0 + 10.0 * i;
        const double lab = bench.environment->read().temperature_c;
        const double sensor = bench.star_sensor->temperatureC();
        offset_sum += sensor - lab;
        if (lab > lab_peak) {
            lab_peak = lab;
            lab_peak_s = t;
        }
        if (sensor > sensor_peak) {
            sensor_peak = sensor;
            sensor_peak_s = t;
        }
        sensor_low = std::min(sensor_low, sensor);
        bench.clock->sleepFor(10.0);
    }
    return {0.5 * (sensor_peak - sensor_low), sensor_peak_s - lab_peak_s, offset_sum / samples};
}

TEST(SimEnvironment, sensorTemperatureFollowsTheLabWithAFirstOrderLag)
{
    const Follow f = sensorFollowing(driftingLab());
    // First-order lag of a sinusoid: gain 1 / sqrt(1 + (w tau)^2) = 0.689 and delay
    // atan(w tau) / w = 463 s, for w tau = 2 pi 600 / 3600.
    const double w_tau = 2.0 * std::numbers::pi * 600.0 / 3600.0;
    EXPECT_NEAR(f.sensor_amplitude_c, 0.2 / std::sqrt(1.0 + w_tau * w_tau), 0.002);
    EXPECT_NEAR(f.lag_s, std::atan(w_tau) / (2.0 * std::numbers::pi / 3600.0), 10.0);
    EXPECT_NEAR(f.mean_offset_c, 2.0, 0.01);  // the electronics run 2 degC warmer on average

    SimConfig at_once = driftingLab();
    at_once.environment.sensor_time_constant_s = 0.0;
    const Follow g = sensorFollowing(at_once);
    EXPECT_NEAR(g.sensor_amplitude_c, 0.2, 1e-4);
    EXPECT_NEAR(g.lag_s, 0.0, 1e-9);
}

TEST(SimEnvironment, laggedDriftSolvesTheFirstOrderEquationFromEquilibrium)
{
    const double a = 0.3, period = 1000.0, tau = 200.0;
    EXPECT_EQ(laggedDrift(a, period, tau, 0.0), 0.0);
    // dy/dt = (drift - y) / tau, by central differences along the way.
    for (double t : {10.0, 150.0, 900.0, 2500.0}) {
        const double h = 0.01;
        const double dydt = (laggedDrift(a, period, tau, t + h) - laggedDrift(a, period, tau, t - h)) / (2.0 * h);
        EXPECT_NEAR(dydt, (slowDrift(a, period, t) - laggedDrift(a, period, tau, t)) / tau, 1e-8) << t;
    }
    EXPECT_EQ(laggedDrift(a, period, 0.0, 250.0), slowDrift(a, period, 250.0));
}

} // namespace
} // namespace starbench::hal::sim
