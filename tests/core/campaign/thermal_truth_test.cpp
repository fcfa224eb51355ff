// Truth recovery of the thermal analysis on the simulated bench, on the virtual clock: a
// chamber steps the sensor through 20, 30, 40, 30, 20 C; at each plateau, once the sensor
// has settled, the star is measured at three table positions, 10 captures each. The
// injected focal-plane coefficient comes back within 5 %, and the hysteresis is 0 (its
// interval holds 0) without one and comes back when one is injected.
#include "core/analysis/thermal.h"
#include "core/run/capture_measurement.h"
#include "core/run/thermal_settle.h"
#include "hal/sim/sim_bench.h"

#include <chrono>
#include <cmath>
#include <gtest/gtest.h>

namespace starbench {
namespace {

constexpr double kShiftXPxPerC = 0.05;
constexpr double kShiftYPxPerC = -0.03;

hal::sim::SimConfig thermalBench(double hysteresis_x_px, double hysteresis_y_px)
{
    hal::sim::SimConfig c;
    c.clock = hal::sim::ClockMode::Virtual;
    c.optics.thermal_shift_x_px_per_c = kShiftXPxPerC;
    c.optics.thermal_shift_y_px_per_c = kShiftYPxPerC;
    c.optics.thermal_hysteresis_x_px = hysteresis_x_px;
    c.optics.thermal_hysteresis_y_px = hysteresis_y_px;
    c.environment.chamber_time_constant_s = 300.0;
    c.environment.sensor_time_constant_s = 600.0;
    return c;
}

struct ProfileRun {
    std::vector<ThermalStep> steps;
    double virtual_s = 0.0;
};

ProfileRun runProfile(const hal::sim::SimConfig &config)
{
    hal::Bench bench = hal::sim::makeSimulatedBench(config);
    bench.star_simulator->setMode(hal::StarSimulatorMode::SingleStar);
    bench.star_simulator->setStarOn(true);
    const std::vector<double> profile{20.0, 30.0, 40.0, 30.0, 20.0};
    const std::vector<hal::TurntablePosition> positions{{0.0, 0.0}, {3.0, 2.0}, {-4.0, -3.0}};
    // The lab's drift moves the sensor by up to 0.015 C/min: the threshold sits above it.
    const ThermalSettleCriterion settle{0.02, 300.0, 10.0, 20000.0};
    EstimatorOptions estimator;
    ProfileRun run;
    const double start_s = bench.clock->nowS();
    for (std::size_t plateau = 0; plateau < profile.size(); ++plateau) {
        bench.environment->setSetpointC(profile[plateau]);
        const ThermalSettleOutcome outcome = waitForThermalSettle(
            [&] { return bench.star_sensor->temperatureC(); }, *bench.clock, settle);
        EXPECT_TRUE(outcome.settled) << "plateau " << plateau << ": " << outcome.text();
        for (std::size_t p = 0; p < positions.size(); ++p) {
            bench.turntable->moveTo(positions[p]);
            EXPECT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(60)));
            bench.clock->sleepFor(0.5);
            const std::optional<SpotMeasurement> found = findStarInFrame(bench.star_sensor->captureFull(), estimator);
            EXPECT_TRUE(found) << "plateau " << plateau << ", position " << p;
            if (!found)
                continue;
            const hal::PixelWindow window = windowCentredOn(found->x_px, found->y_px, 15);
            ThermalStep step{static_cast<int>(plateau), profile[plateau], static_cast<int>(p), 0.0, {}, {}};
            for (int k = 0; k < 10; ++k) {
                const CaptureRecord capture =
                    measureCapture(bench.star_sensor->captureWindow(window), window,
                                   CentroidEstimator::IterativeWeightedCog, estimator, false);
                step.x_px.push_back(capture.x_px);
                step.y_px.push_back(capture.y_px);
                step.sensor_temperature_c += bench.star_sensor->temperatureC() / 10.0;
            }
            run.steps.push_back(step);
        }
    }
    run.virtual_s = bench.clock->nowS() - start_s;
    return run;
}

bool holds(const ConfidenceInterval &interval, double value)
{
    return interval.lower <= value && value <= interval.upper;
}

constexpr double kPixelArcsec = 20.0 * 3600.0 / 2048.0;

TEST(ThermalTruth, theCoefficientComesBackWithin5PercentAndNoHysteresis)
{
    const ProfileRun run = runProfile(thermalBench(0.0, 0.0));
    ASSERT_EQ(run.steps.size(), 15u);
    EXPECT_GT(run.virtual_s, 5 * 2000.0);  // five plateaus of a 600 s sensor lag, in virtual time
    const ThermalResult r = analyseThermal(run.steps, kPixelArcsec);
    const double x_truth = kShiftXPxPerC * kPixelArcsec;
    const double y_truth = kShiftYPxPerC * kPixelArcsec;
    RecordProperty("coefficient_x_arcsec_per_c", std::to_string(r.x.coefficient_arcsec_per_c));
    RecordProperty("coefficient_y_arcsec_per_c", std::to_string(r.y.coefficient_arcsec_per_c));
    RecordProperty("hysteresis_x_arcsec", std::to_string(r.x.hysteresis_arcsec));
    EXPECT_NEAR(r.x.coefficient_arcsec_per_c, x_truth, 0.05 * std::fabs(x_truth));
    EXPECT_NEAR(r.y.coefficient_arcsec_per_c, y_truth, 0.05 * std::fabs(y_truth));
    EXPECT_TRUE(holds(r.x.coefficient_interval, x_truth))
        << r.x.coefficient_interval.lower << " .. " << r.x.coefficient_interval.upper;
    EXPECT_EQ(r.hysteresis_pairs, 6);
    EXPECT_TRUE(holds(r.x.hysteresis_interval, 0.0))
        << r.x.hysteresis_interval.lower << " .. " << r.x.hysteresis_interval.upper;
    EXPECT_TRUE(holds(r.y.hysteresis_interval, 0.0))
        << r.y.hysteresis_interval.lower << " .. " << r.y.hysteresis_interval.upper;
    // The plateaus reach their setpoints plus the sensor's 2 C above the chamber's air.
    ASSERT_EQ(r.plateaus.size(), 5u);
    EXPECT_NEAR(r.plateaus[2].sensor_temperature_c, 42.0, 0.5);
}

TEST(ThermalTruth, anInjectedHysteresisComesBack)
{
    const double hx_px = 0.15, hy_px = -0.08;
    const ProfileRun run = runProfile(thermalBench(hx_px, hy_px));
    const ThermalResult r = analyseThermal(run.steps, kPixelArcsec);
    RecordProperty("hysteresis_x_arcsec", std::to_string(r.x.hysteresis_arcsec));
    RecordProperty("hysteresis_y_arcsec", std::to_string(r.y.hysteresis_arcsec));
    EXPECT_NEAR(r.x.hysteresis_arcsec, hx_px * kPixelArcsec, 0.1 * hx_px * kPixelArcsec);
    EXPECT_NEAR(r.y.hysteresis_arcsec, hy_px * kPixelArcsec, 0.1 * std::fabs(hy_px) * kPixelArcsec);
    EXPECT_FALSE(holds(r.x.hysteresis_interval, 0.0));
    EXPECT_FALSE(holds(r.y.hysteresis_interval, 0.0));
    EXPECT_NEAR(r.x.coefficient_arcsec_per_c, kShiftXPxPerC * kPixelArcsec, 0.05 * kShiftXPxPerC * kPixelArcsec);
}

} // namespace
} // namespace starbench
