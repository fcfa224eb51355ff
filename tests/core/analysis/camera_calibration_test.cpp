#include "core/analysis/camera_calibration.h"

#include "spatial_synthetic.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

namespace starbench {
namespace {

using synthetic::makeGrid;
using synthetic::nominalPinhole;

// The nominal camera with the errors a real mounting brings: focal length +0.2 %,
// 30" about each sensor axis, principal point off by (0.8, -0.6) px.
PinholeCamera misalignedTruth()
{
    PinholeCamera truth = nominalPinhole();
    truth.focal_length_px *= 1.002;
    truth.principal_point_px += Eigen::Vector2d(0.8, -0.6);
    truth.mounting_rotation_rad = Eigen::Vector3d::Constant(Angle::arcseconds(30.0).inRadians());
    return truth;
}

std::vector<Eigen::Vector2d> meanCentroids(const synthetic::SyntheticGrid &grid)
{
    std::vector<Eigen::Vector2d> out;
    for (const auto &p : grid.positions) {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        for (const auto &c : p.centroids)
            sum += Eigen::Vector2d(c.x_px, c.y_px);
        out.push_back(sum / static_cast<double>(p.centroids.size()));
    }
    return out;
}

CameraCalibrationOptions estimatingThePrincipalPoint()
{
    CameraCalibrationOptions options;
    options.principal_point = PrincipalPointMode::Estimated;
    return options;
}

TEST(CameraCalibration, recoversFocalLengthMisalignmentAndPrincipalPoint)
{
    const PinholeCamera truth = misalignedTruth();
    const auto grid = makeGrid(5000, 20, truth, {}, 0.02, 21);
    const auto calibration = calibratePinholeCamera(grid.table_directions, meanCentroids(grid), nominalPinhole(),
                                                    estimatingThePrincipalPoint());
    EXPECT_TRUE(calibration.principal_point_estimated);
    ASSERT_EQ(calibration.parameters.size(), 6u);
    EXPECT_TRUE(calibration.converged);
    EXPECT_NEAR(calibration.focalLengthChange(), 0.002, 2e-5);
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR(calibration.mountingAngle(axis).inArcseconds(), 30.0, 1.0) << "axis " << axis;
    EXPECT_NEAR(calibration.estimated.principal_point_px.x(), truth.principal_point_px.x(), 0.05);
    EXPECT_NEAR(calibration.estimated.principal_point_px.y(), truth.principal_point_px.y(), 0.05);
    // The reported standard errors are honest: every error within 4 of them.
    EXPECT_LT(std::fabs(calibration.estimated.focal_length_px - truth.focal_length_px),
              4.0 * calibration.focal_length_std_px);
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_LT(std::fabs(calibration.estimated.mounting_rotation_rad(axis) - truth.mounting_rotation_rad(axis)),
                  4.0 * calibration.mounting_rotation_std_rad(axis));
    // Residuals fall from the misalignment's pixels to the noise of a 20-centroid mean.
    EXPECT_GT(calibration.rms_residual_before_px, 1.0);
    // RMS of the residual vector length: sqrt(2) times the per-axis noise.
    EXPECT_NEAR(calibration.rms_residual_after_px, std::sqrt(2.0) * 0.02 / std::sqrt(20.0), 0.0005);
    EXPECT_EQ(calibration.residuals_px.size(), 5000u);
}

TEST(CameraCalibration, isExactOnNoiseFreeData)
{
    const PinholeCamera truth = misalignedTruth();
    const auto grid = makeGrid(200, 1, truth, {}, 0.0, 22);
    const auto calibration = calibratePinholeCamera(grid.table_directions, grid.distorted_px, nominalPinhole(),
                                                    estimatingThePrincipalPoint());
    EXPECT_NEAR(calibration.estimated.focal_length_px, truth.focal_length_px, 1e-6);
    EXPECT_NEAR((calibration.estimated.principal_point_px - truth.principal_point_px).norm(), 0.0, 1e-6);
    EXPECT_NEAR((calibration.estimated.mounting_rotation_rad - truth.mounting_rotation_rad).norm(), 0.0, 1e-10);
    EXPECT_LT(calibration.rms_residual_after_px, 1e-8);
}

// Over the method's +-9 deg grid a principal-point shift and a mounting rotation move the
// stars alike (correlation beyond 0.9999 in size), so by default the principal point is held and
// said to be: the rotation takes the offset, and every estimate has a standard error.
TEST(CameraCalibration, holdsThePrincipalPointWhenTheGridCannotSeparateItFromTheRotation)
{
    PinholeCamera truth = nominalPinhole();
    truth.mounting_rotation_rad = Eigen::Vector3d(30.0, -20.0, 60.0) * Angle::kRadPerArcsec;
    const auto grid = makeGrid(2000, 5, truth, {}, 0.02, 24);
    const auto calibration = calibratePinholeCamera(grid.table_directions, meanCentroids(grid), nominalPinhole());
    EXPECT_EQ(calibration.principal_point_mode, PrincipalPointMode::Auto);
    EXPECT_FALSE(calibration.principal_point_estimated);
    EXPECT_GT(std::fabs(calibration.principal_point_rotation_correlation.correlation), 0.9999);
    EXPECT_EQ(calibration.estimated.principal_point_px, nominalPinhole().principal_point_px);
    EXPECT_EQ(calibration.principal_point_std_px, Eigen::Vector2d::Zero());
    ASSERT_EQ(calibration.parameters.size(), 4u);
    EXPECT_EQ(calibration.parameters[0].name, "focal_length");
    EXPECT_EQ(calibration.parameters[1].name, "rotation_x");
    EXPECT_EQ(calibration.parameters[3].unit, "arcsec");
    const double truth_arcsec[3] = {30.0, -20.0, 60.0};
    for (int axis = 0; axis < 3; ++axis) {
        const CalibrationParameter &p = calibration.parameters[static_cast<std::size_t>(1 + axis)];
        EXPECT_GT(p.std_error, 0.0);
        EXPECT_LT(std::fabs(p.value - truth_arcsec[axis]), 4.0 * p.std_error) << p.name;
    }
    // Without the principal point the estimates are nearly independent and well conditioned.
    ASSERT_FALSE(calibration.largest_correlations.empty());
    EXPECT_LT(std::fabs(calibration.largest_correlations.front().correlation), 0.9);
    EXPECT_LT(calibration.normal_matrix_condition_number, 1e3);
}

// A tangential distortion is what the weak direction of the full model looks like: with the
// principal point estimated it comes out pixels off where none was injected, with a
// compensating rotation; held, it stays where it is and the rotation stays near its truth.
TEST(CameraCalibration, aTangentialDistortionDoesNotMoveAHeldPrincipalPoint)
{
    PinholeCamera truth = nominalPinhole();
    std::vector<Eigen::Vector3d> directions;
    std::vector<Eigen::Vector2d> pixels;
    const double p1 = 2e-4, p2 = -3e-4;  // Brown-Conrady decentring, normalised coordinates
    const auto grid = makeGrid(2000, 1, truth, {}, 0.0, 25);
    for (std::size_t i = 0; i < grid.table_directions.size(); ++i) {
        const Eigen::Vector2d n = (grid.distorted_px[i] - truth.principal_point_px) / truth.focal_length_px;
        const double r2 = n.squaredNorm();
        const Eigen::Vector2d d(2.0 * p1 * n.x() * n.y() + p2 * (r2 + 2.0 * n.x() * n.x()),
                                p1 * (r2 + 2.0 * n.y() * n.y()) + 2.0 * p2 * n.x() * n.y());
        directions.push_back(grid.table_directions[i]);
        pixels.push_back(grid.distorted_px[i] + truth.focal_length_px * d);
    }
    const auto estimated = calibratePinholeCamera(directions, pixels, nominalPinhole(), estimatingThePrincipalPoint());
    const auto held = calibratePinholeCamera(directions, pixels, nominalPinhole());
    const double estimated_offset_px = (estimated.estimated.principal_point_px - truth.principal_point_px).norm();
    std::printf("tangential distortion: principal point estimated %.2f px off (rotation %.1f, %.1f arcsec); "
                "held: rotation %.2f, %.2f arcsec\n",
                estimated_offset_px, estimated.parameters[4].value, estimated.parameters[5].value,
                held.parameters[1].value, held.parameters[2].value);
    EXPECT_GT(estimated_offset_px, 1.0);
    EXPECT_FALSE(held.principal_point_estimated);
    EXPECT_EQ(held.estimated.principal_point_px, truth.principal_point_px);
    // The held model's rotation takes up only the distortion's own mean shift (well under
    // the estimated model's compensating rotation of the offset / f).
    const double compensating_arcsec = estimated_offset_px / truth.focal_length_px / Angle::kRadPerArcsec;
    EXPECT_LT(std::hypot(held.parameters[1].value, held.parameters[2].value), 0.5 * compensating_arcsec);
}

// On a wide field the projection separates the two: Auto estimates the principal point.
TEST(CameraCalibration, estimatesThePrincipalPointWhenAWideFieldSeparatesIt)
{
    PinholeCamera nominal;
    nominal.focal_length_px = 1024.0 / std::tan(Angle::degrees(45.0).inRadians());  // 90 deg field
    nominal.principal_point_px = Eigen::Vector2d(1023.5, 1023.5);
    PinholeCamera truth = nominal;
    truth.principal_point_px += Eigen::Vector2d(12.0, -8.0);
    const auto grid = makeGrid(2000, 1, truth, {}, 0.01, 26, Angle::degrees(40.0));
    const auto calibration = calibratePinholeCamera(grid.table_directions, meanCentroids(grid), nominal);
    EXPECT_LT(std::fabs(calibration.principal_point_rotation_correlation.correlation), 0.99);
    EXPECT_TRUE(calibration.principal_point_estimated);
    EXPECT_EQ(calibration.parameters.size(), 6u);
    EXPECT_NEAR(calibration.estimated.principal_point_px.x(), truth.principal_point_px.x(), 0.05);
    EXPECT_NEAR(calibration.estimated.principal_point_px.y(), truth.principal_point_px.y(), 0.05);
    CameraCalibrationOptions fixed;
    fixed.principal_point = PrincipalPointMode::Fixed;
    EXPECT_FALSE(calibratePinholeCamera(grid.table_directions, meanCentroids(grid), nominal, fixed)
                     .principal_point_estimated);
}

TEST(CameraCalibration, namesItsPrincipalPointModes)
{
    for (PrincipalPointMode mode : {PrincipalPointMode::Auto, PrincipalPointMode::Fixed, PrincipalPointMode::Estimated})
        EXPECT_EQ(principalPointModeFromName(principalPointModeName(mode)), mode);
    EXPECT_THROW(principalPointModeFromName("free"), std::invalid_argument);
}

TEST(CameraCalibration, rejectsPositionsThatCannotSeparateTheParameters)
{
    // Every star on one row: nothing fixes the principal point's y against a tilt.
    std::vector<Eigen::Vector3d> directions;
    std::vector<Eigen::Vector2d> pixels;
    const PinholeCamera camera = nominalPinhole();
    for (int i = 0; i < 50; ++i) {
        directions.push_back(starDirectionInSensor({Angle::degrees(-8.0 + 0.3 * i), Angle::degrees(0.0)}));
        pixels.push_back(camera.project(directions.back()));
    }
    EXPECT_THROW(calibratePinholeCamera(directions, pixels, camera, estimatingThePrincipalPoint()),
                 std::invalid_argument);
}

TEST(CameraCalibration, rejectsTooFewOrNonFinitePositions)
{
    const auto grid = makeGrid(5, 1, nominalPinhole(), {}, 0.0, 23);
    EXPECT_THROW(calibratePinholeCamera(grid.table_directions, grid.distorted_px, nominalPinhole()),
                 std::invalid_argument);
    auto big = makeGrid(40, 1, nominalPinhole(), {}, 0.0, 24);
    big.distorted_px[7].x() = std::numeric_limits<double>::quiet_NaN();
    try {
        calibratePinholeCamera(big.table_directions, big.distorted_px, nominalPinhole());
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("position 7"), std::string::npos) << e.what();
    }
    big.distorted_px.pop_back();
    EXPECT_THROW(calibratePinholeCamera(big.table_directions, big.distorted_px, nominalPinhole()),
                 std::invalid_argument);
}

} // namespace
} // namespace starbench
