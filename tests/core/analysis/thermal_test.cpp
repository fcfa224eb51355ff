// The thermal analysis on synthetic plateaus: a known coefficient, curvature and hysteresis
// are recovered with intervals that hold them, and bad input is refused by name.
#include "core/analysis/thermal.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>

namespace starbench {
namespace {

constexpr double kPixelArcsec = 35.0;

struct Truth {
    double x_px_per_c = 0.04;
    double y_px_per_c = -0.015;
    double x_px_per_c2 = 0.0;
    double hysteresis_x_px = 0.0;
    double hysteresis_y_px = 0.0;
    double noise_px = 0.01;
};

// Profile 20, 30, 40, 30, 20 at three positions, 10 captures each; the sensor sits a
// little off each setpoint as a settled sensor does.
std::vector<ThermalStep> plateaus(const Truth &truth, unsigned seed)
{
    const std::vector<double> profile{20.0, 30.0, 40.0, 30.0, 20.0};
    const double start_px[3][2] = {{1023.5, 1023.5}, {1500.2, 1480.7}, {560.3, 610.9}};
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, truth.noise_px);
    std::vector<ThermalStep> steps;
    for (int plateau = 0; plateau < 5; ++plateau) {
        const bool down = plateau >= 3;
        const double t = profile[static_cast<std::size_t>(plateau)] + 0.02 * (plateau % 2 ? 1 : -1);
        const double dt = t - 20.0;
        for (int p = 0; p < 3; ++p) {
            ThermalStep s{plateau, profile[static_cast<std::size_t>(plateau)], p, t, {}, {}};
            for (int k = 0; k < 10; ++k) {
                s.x_px.push_back(start_px[p][0] + truth.x_px_per_c * dt + truth.x_px_per_c2 * dt * dt
                                 + (down ? truth.hysteresis_x_px : 0.0) + noise(rng));
                s.y_px.push_back(start_px[p][1] + truth.y_px_per_c * dt + (down ? truth.hysteresis_y_px : 0.0)
                                 + noise(rng));
            }
            steps.push_back(s);
        }
    }
    return steps;
}

bool holds(const ConfidenceInterval &interval, double value)
{
    return interval.lower <= value && value <= interval.upper;
}

TEST(Thermal, recoversTheCoefficientWithAnIntervalAndNoHysteresis)
{
    const Truth truth;
    const ThermalResult r = analyseThermal(plateaus(truth, 3), kPixelArcsec);
    const double x_truth = truth.x_px_per_c * kPixelArcsec;
    const double y_truth = truth.y_px_per_c * kPixelArcsec;
    EXPECT_NEAR(r.x.coefficient_arcsec_per_c, x_truth, 0.05 * std::fabs(x_truth));
    EXPECT_NEAR(r.y.coefficient_arcsec_per_c, y_truth, 0.05 * std::fabs(y_truth));
    EXPECT_TRUE(holds(r.x.coefficient_interval, x_truth));
    EXPECT_TRUE(holds(r.y.coefficient_interval, y_truth));
    EXPECT_LT(r.x.coefficient_interval.upper - r.x.coefficient_interval.lower, 0.1 * x_truth);
    EXPECT_EQ(r.hysteresis_pairs, 6);  // 30 and 20 C on both legs, at three positions
    EXPECT_TRUE(holds(r.x.hysteresis_interval, 0.0));
    EXPECT_TRUE(holds(r.y.hysteresis_interval, 0.0));
    ASSERT_EQ(r.plateaus.size(), 5u);
    EXPECT_FALSE(r.plateaus[2].down_leg);
    EXPECT_TRUE(r.plateaus[3].down_leg);
    EXPECT_NEAR(r.plateaus[2].bias_x_arcsec, x_truth * 20.04, 0.05);
    EXPECT_TRUE(holds(r.x.quadratic_interval, 0.0));
    EXPECT_EQ(r.positions, 3);
}

TEST(Thermal, recoversAnInjectedHysteresisAndKeepsItOutOfTheCoefficient)
{
    Truth truth;
    truth.hysteresis_x_px = 0.2;
    truth.hysteresis_y_px = -0.08;
    const ThermalResult r = analyseThermal(plateaus(truth, 5), kPixelArcsec);
    EXPECT_NEAR(r.x.hysteresis_arcsec, 0.2 * kPixelArcsec, 0.05 * 0.2 * kPixelArcsec);
    EXPECT_NEAR(r.y.hysteresis_arcsec, -0.08 * kPixelArcsec, 0.05 * 0.08 * kPixelArcsec);
    EXPECT_TRUE(holds(r.x.hysteresis_interval, 0.2 * kPixelArcsec));
    EXPECT_FALSE(holds(r.x.hysteresis_interval, 0.0));
    EXPECT_NEAR(r.x.coefficient_arcsec_per_c, truth.x_px_per_c * kPixelArcsec, 0.05 * truth.x_px_per_c * kPixelArcsec);
}

TEST(Thermal, theQuadraticFitFindsACurvature)
{
    Truth truth;
    truth.x_px_per_c2 = 0.002;
    const ThermalResult r = analyseThermal(plateaus(truth, 7), kPixelArcsec);
    EXPECT_NEAR(r.x.quadratic_arcsec_per_c2, 0.002 * kPixelArcsec, 0.1 * 0.002 * kPixelArcsec);
    EXPECT_FALSE(holds(r.x.quadratic_interval, 0.0));
    EXPECT_LT(r.x.quadratic_rms_arcsec, r.x.linear_rms_arcsec);
    EXPECT_NEAR(r.x.quadratic_slope_arcsec_per_c, 0.04 * kPixelArcsec, 0.05 * 0.04 * kPixelArcsec);
}

TEST(Thermal, anUpOnlyProfileHasNoHysteresisAndSaysSo)
{
    std::vector<ThermalStep> steps = plateaus(Truth{}, 9);
    steps.resize(9);  // 20, 30, 40
    const ThermalResult r = analyseThermal(steps, kPixelArcsec);
    EXPECT_TRUE(std::isnan(r.x.hysteresis_arcsec));
    EXPECT_EQ(r.hysteresis_pairs, 0);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.back().find("no down leg"), std::string::npos);
    EXPECT_TRUE(std::isfinite(r.x.coefficient_arcsec_per_c));
}

std::string refusal(const std::vector<ThermalStep> &steps, double pixel_angle = kPixelArcsec)
{
    try {
        analyseThermal(steps, pixel_angle);
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "accepted";
}

TEST(Thermal, badInputIsRefusedByName)
{
    EXPECT_NE(refusal({}).find("no steps"), std::string::npos);
    std::vector<ThermalStep> steps = plateaus(Truth{}, 11);
    EXPECT_NE(refusal(steps, 0.0).find("pixel angle"), std::string::npos);
    std::vector<ThermalStep> uneven = steps;
    uneven[4].y_px.pop_back();
    EXPECT_NE(refusal(uneven).find("plateau 1, position 1 has 10 x and 9 y"), std::string::npos) << refusal(uneven);
    std::vector<ThermalStep> missing = steps;
    missing.erase(missing.begin() + 7);
    EXPECT_NE(refusal(missing).find("position 1 was not measured on plateau 2"), std::string::npos) << refusal(missing);
    std::vector<ThermalStep> flat(steps.begin(), steps.begin() + 3);
    EXPECT_NE(refusal(flat).find("same temperature"), std::string::npos) << refusal(flat);
    std::vector<ThermalStep> bad = steps;
    bad[2].sensor_temperature_c = std::nan("");
    EXPECT_NE(refusal(bad).find("sensor temperature is not finite"), std::string::npos) << refusal(bad);
}

} // namespace
} // namespace starbench
