#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench {
namespace {

const CameraModel kCamera = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);

TEST(CameraModel, focalLengthFromFieldOfView)
{
    EXPECT_NEAR(kCamera.focalLengthPx(), 1024.0 / std::tan(10.0 * std::numbers::pi / 180.0), 1e-9);
    EXPECT_DOUBLE_EQ(kCamera.principalPointPx().x(), 1023.5);
}

TEST(CameraModel, edgeOfTheFieldLandsOnTheDetectorEdge)
{
    const double half = 10.0 * std::numbers::pi / 180.0;
    const auto pixel = kCamera.project({std::sin(half), 0.0, std::cos(half)});
    ASSERT_TRUE(pixel);
    EXPECT_NEAR(pixel->x(), 1023.5 + 1024.0, 1e-9);  // the outer edge of the last pixel
}

TEST(CameraModel, projectAndUnprojectAreInverse)
{
    for (const Eigen::Vector2d &p : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1500.25, 333.75),
                                    Eigen::Vector2d(2047.0, 2047.0)}) {
        const auto back = kCamera.project(kCamera.unproject(p));
        ASSERT_TRUE(back);
        EXPECT_NEAR((*back - p).norm(), 0.0, 1e-9);
    }
    EXPECT_FALSE(kCamera.project({0.0, 0.0, -1.0}));
}

TEST(TurntableKinematics, zeroAnglesPutTheStarOnTheBoresight)
{
    const Eigen::Vector3d d = starDirectionInSensor({Angle::degrees(0.0), Angle::degrees(0.0)});
    EXPECT_NEAR((d - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
}

TEST(TurntableKinematics, positiveRotationMovesTheStarTowardsIncreasingColumn)
{
    const auto p = kCamera.project(starDirectionInSensor({Angle::degrees(1.0), Angle::degrees(0.0)}));
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x() - 1023.5, kCamera.focalLengthPx() * std::tan(std::numbers::pi / 180.0), 1e-9);
    EXPECT_NEAR(p->y(), 1023.5, 1e-9);
    const auto q = kCamera.project(starDirectionInSensor({Angle::degrees(0.0), Angle::degrees(1.0)}));
    ASSERT_TRUE(q);
    EXPECT_GT(q->y(), 1023.5 + 100.0);
}

TEST(TurntableKinematics, inverseRecoversTheAngles)
{
    const TableAngles in{Angle::degrees(7.3), Angle::degrees(-4.1)};
    const TableAngles out = tableAnglesForDirection(starDirectionInSensor(in));
    EXPECT_NEAR(out.rotation.inArcseconds(), in.rotation.inArcseconds(), 1e-6);
    EXPECT_NEAR(out.tilt.inArcseconds(), in.tilt.inArcseconds(), 1e-6);
    EXPECT_THROW(tableAnglesForDirection({0.0, 0.0, -1.0}), std::invalid_argument);
}

TEST(TurntableKinematics, anglesForAPixelPutTheStarOnThatPixel)
{
    const Eigen::Vector2d wanted(300.25, 1800.5);
    const TableAngles a = tableAnglesForDirection(kCamera.unproject(wanted));
    const auto got = kCamera.project(starDirectionInSensor(a));
    ASSERT_TRUE(got);
    EXPECT_NEAR((*got - wanted).norm(), 0.0, 1e-9);
}

} // namespace
} // namespace starbench
