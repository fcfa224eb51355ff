#include "core/analysis/camera_calibration.h"

#include "spatial_synthetic.h"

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

TEST(CameraCalibration, recoversFocalLengthMisalignmentAndPrincipalPoint)
{
    const PinholeCamera truth = misalignedTruth();
    const auto grid = makeGrid(5000, 20, truth, {}, 0.02, 21);
    const auto calibration = calibratePinholeCamera(grid.table_directions, meanCentroids(grid), nominalPinhole());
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
    const auto calibration = calibratePinholeCamera(grid.table_directions, grid.distorted_px, nominalPinhole());
    EXPECT_NEAR(calibration.estimated.focal_length_px, truth.focal_length_px, 1e-6);
    EXPECT_NEAR((calibration.estimated.principal_point_px - truth.principal_point_px).norm(), 0.0, 1e-6);
    EXPECT_NEAR((calibration.estimated.mounting_rotation_rad - truth.mounting_rotation_rad).norm(), 0.0, 1e-10);
    EXPECT_LT(calibration.rms_residual_after_px, 1e-8);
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
    EXPECT_THROW(calibratePinholeCamera(directions, pixels, camera), std::invalid_argument);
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
