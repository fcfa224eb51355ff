#include "core/analysis/sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace starbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A step at `magnitude` and `position` with `detected` of `trials` captures found, their
// centroids normal about (100, 200) with `sigma_px`.
SensitivityStep stepOf(double magnitude, int position, int trials, int detected, double sigma_px,
                       std::mt19937_64 &engine)
{
    std::normal_distribution<double> noise(0.0, sigma_px);
    SensitivityStep step;
    step.magnitude = magnitude;
    step.position = position;
    for (int k = 0; k < trials; ++k) {
        if (k < detected)
            step.captures.push_back({100.0 + noise(engine), 200.0 + noise(engine), true, false, 1000.0});
        else
            step.captures.push_back({kNaN, kNaN, false, false, 0.0});
    }
    return step;
}

TEST(Sensitivity, theWilsonIntervalMatchesItsClosedFormAndStaysInsideZeroToOne)
{
    // 8 of 10 at 95 %: centre (0.8 + 1.92/10) / 1.384, half 1.96 / 1.384 * sqrt(0.016 + 0.0096) (Wilson 1927).
    const ConfidenceInterval i = wilsonInterval(8, 10, 0.95);
    const double z = 1.959963985;
    const double centre = (0.8 + z * z / 20.0) / (1.0 + z * z / 10.0);
    const double half = z / (1.0 + z * z / 10.0) * std::sqrt(0.8 * 0.2 / 10.0 + z * z / 400.0);
    EXPECT_NEAR(i.lower, centre - half, 1e-9);
    EXPECT_NEAR(i.upper, centre + half, 1e-9);
    EXPECT_NEAR(i.lower, 0.4902, 1e-4);
    EXPECT_NEAR(i.upper, 0.9433, 1e-4);
    // All or none detected: an interval of nonzero width that touches the bound.
    const ConfidenceInterval all = wilsonInterval(20, 20, 0.95);
    EXPECT_NEAR(all.upper, 1.0, 1e-12);
    EXPECT_NEAR(all.lower, 0.8389, 1e-4);
    const ConfidenceInterval none = wilsonInterval(0, 20, 0.95);
    EXPECT_EQ(none.lower, 0.0);
    EXPECT_NEAR(none.upper, 0.1611, 1e-4);
    EXPECT_THROW(wilsonInterval(3, 2, 0.95), std::invalid_argument);
    EXPECT_THROW(wilsonInterval(0, 0, 0.95), std::invalid_argument);
    EXPECT_THROW(wilsonInterval(1, 2, 1.0), std::invalid_argument);
}

TEST(Sensitivity, theLimitingMagnitudeIsInterpolatedWhereDetectionFallsThroughTheLevel)
{
    std::mt19937_64 engine(3);
    std::vector<SensitivityStep> steps;
    // Two positions; detection 1, 1, 0.95, 0.75, 0.2 at magnitudes 5 .. 7 in 0.5.
    const int detected[] = {40, 40, 38, 30, 8};
    for (int position = 0; position < 2; ++position)
        for (int k = 0; k < 5; ++k)
            steps.push_back(stepOf(5.0 + 0.5 * k, position, 40, detected[k], 0.01 * (1 + k), engine));
    const SensitivityResult r = analyseSensitivity(steps, 35.0);
    ASSERT_EQ(r.magnitudes.size(), 5u);
    EXPECT_EQ(r.positions, 2);
    EXPECT_EQ(r.magnitudes[2].trials, 80);
    EXPECT_EQ(r.magnitudes[2].detected, 76);
    EXPECT_DOUBLE_EQ(r.magnitudes[3].detection_probability, 0.75);
    // 0.95 at 6.0, 0.75 at 6.5: 0.9 is a quarter of the way.
    ASSERT_TRUE(r.limiting_magnitude);
    EXPECT_NEAR(*r.limiting_magnitude, 6.125, 1e-12);
    // The NEA is the pooled spread: 80 samples each of 0.01 px and 0.05 px, known to ~8 %.
    EXPECT_NEAR(r.magnitudes[0].nea_x_px, 0.01, 0.002);
    EXPECT_NEAR(r.magnitudes[4].nea_y_px, 0.05, 0.02);
    EXPECT_NEAR(r.magnitudes[0].nea_x_arcsec, 35.0 * r.magnitudes[0].nea_x_px, 1e-12);
    EXPECT_EQ(r.magnitudes[0].nea_degrees_of_freedom, 2 * 39);
    // Without a noise model there is no bound, and a note says what to give.
    EXPECT_TRUE(std::isnan(r.magnitudes[0].bound_x_px));
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().find("sensitivity.psf_sigma_px"), std::string::npos);

    // At a level of 0.5 the fall is between 6.5 (0.75) and 7 (0.2).
    SensitivityOptions half;
    half.detection_probability = 0.5;
    EXPECT_NEAR(*analyseSensitivity(steps, 35.0, half).limiting_magnitude, 6.5 + 0.5 * 0.25 / 0.55, 1e-12);
}

TEST(Sensitivity, aLadderThatNeverFallsOrStartsBelowGivesNoLimitAndSaysWhy)
{
    std::mt19937_64 engine(5);
    std::vector<SensitivityStep> bright{stepOf(2.0, 0, 20, 20, 0.01, engine), stepOf(3.0, 0, 20, 20, 0.01, engine)};
    const SensitivityResult r = analyseSensitivity(bright, 35.0);
    EXPECT_FALSE(r.limiting_magnitude);
    EXPECT_NE(r.limiting_note.find("fainter than the ladder"), std::string::npos) << r.limiting_note;
    std::vector<SensitivityStep> faint{stepOf(9.0, 0, 20, 10, 0.1, engine), stepOf(10.0, 0, 20, 0, 0.1, engine)};
    const SensitivityResult f = analyseSensitivity(faint, 35.0);
    EXPECT_FALSE(f.limiting_magnitude);
    EXPECT_NE(f.limiting_note.find("brighter than the ladder"), std::string::npos) << f.limiting_note;
    // Nothing detected: no NEA, and no crash.
    EXPECT_TRUE(std::isnan(f.magnitudes[1].nea_x_px));
}

TEST(Sensitivity, theBoundScalesFromTheBrightestWholeRungAndFallsAsTheStarBrightens)
{
    std::mt19937_64 engine(7);
    std::vector<SensitivityStep> steps{stepOf(4.0, 0, 30, 30, 0.01, engine), stepOf(6.5, 0, 30, 30, 0.02, engine)};
    SensitivityOptions o;
    o.noise.psf_sigma_px = 0.8;
    o.noise.pixel_noise_e = 5.0;
    o.noise.gain_e_per_adu = 2.0;
    const SensitivityResult r = analyseSensitivity(steps, 35.0, o);
    EXPECT_EQ(r.reference_magnitude, 4.0);
    EXPECT_DOUBLE_EQ(r.reference_electrons, 2000.0);  // gain x the median energy of 1000 ADU
    EXPECT_NEAR(r.magnitudes[1].electrons, 200.0, 1e-9);  // 2.5 mag fainter: a tenth
    ASSERT_TRUE(std::isfinite(r.magnitudes[0].bound_x_px));
    EXPECT_LT(r.magnitudes[0].bound_x_px, r.magnitudes[1].bound_x_px);
    EXPECT_GT(r.magnitudes[0].bound_x_px, 0.0);
}

TEST(Sensitivity, badInputIsRefusedByName)
{
    std::mt19937_64 engine(9);
    const std::vector<SensitivityStep> steps{stepOf(4.0, 0, 5, 5, 0.01, engine)};
    EXPECT_THROW(analyseSensitivity({}, 35.0), std::invalid_argument);
    EXPECT_THROW(analyseSensitivity(steps, 0.0), std::invalid_argument);
    SensitivityOptions o;
    o.detection_probability = 1.0;
    try {
        analyseSensitivity(steps, 35.0, o);
        ADD_FAILURE() << "a detection probability of 1 was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("sensitivity.detection_probability"), std::string::npos);
    }
    std::vector<SensitivityStep> empty{SensitivityStep{5.0, 0, {}}};
    EXPECT_THROW(analyseSensitivity(empty, 35.0), std::invalid_argument);
}

} // namespace
} // namespace starbench
