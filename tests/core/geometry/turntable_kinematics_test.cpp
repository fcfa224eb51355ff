#include "core/geometry/turntable_kinematics.h"
#include "kinematics_configs.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace starbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TableAngles degrees(double rotation_deg, double tilt_deg)
{
    return {Angle::degrees(rotation_deg), Angle::degrees(tilt_deg)};
}

TEST(TurntableKinematics, defaultConfigurationReproducesTheFreeFunctionsExactly)
{
    const TurntableKinematics kinematics;
    for (double a = -14.0; a <= 14.0; a += 1.75) {
        for (double b = -14.0; b <= 14.0; b += 2.25) {
            const Eigen::Vector3d expected = starDirectionInSensor(degrees(a, b));
            const Eigen::Vector3d got = kinematics.starDirection(degrees(a, b));
            EXPECT_EQ(got.x(), expected.x());
            EXPECT_EQ(got.y(), expected.y());
            EXPECT_EQ(got.z(), expected.z());
            const TableAngles free_inverse = tableAnglesForDirection(expected);
            const TableAngles class_inverse = kinematics.anglesForDirection(expected);
            EXPECT_EQ(class_inverse.rotation.inRadians(), free_inverse.rotation.inRadians());
            EXPECT_EQ(class_inverse.tilt.inRadians(), free_inverse.tilt.inRadians());
        }
    }
}

TEST(TurntableKinematics, axisOrderDecidesWhichStageCarriesWhich)
{
    TurntableConfig tilt_outer_rotation;
    tilt_outer_rotation.order = AxisOrder::kTiltCarriedByRotation;
    const double a = 7.0 * kDeg;
    const double b = -5.0 * kDeg;
    // Tilt carried by rotation: d = R_x(-b) R_y(a) e_z = (sin a, cos a sin b, cos a cos b).
    const Eigen::Vector3d d = TurntableKinematics(tilt_outer_rotation).starDirection(degrees(7.0, -5.0));
    EXPECT_NEAR((d - Eigen::Vector3d(std::sin(a), std::cos(a) * std::sin(b), std::cos(a) * std::cos(b))).norm(),
                0.0, 1e-15);
    EXPECT_GT((d - starDirectionInSensor(degrees(7.0, -5.0))).norm(), 5e-4);  // 8e-4: the orders differ
}

TEST(TurntableKinematics, positiveAnglesMoveTheStarAsConfigured)
{
    for (const TurntableConfig &c : test::allTurntableConfigs(0.0, 0.0)) {
        const TurntableKinematics kinematics(c);
        const Eigen::Vector3d by_rotation = kinematics.starDirection(degrees(1.0, 0.0));
        const Eigen::Vector3d by_tilt = kinematics.starDirection(degrees(0.0, 1.0));
        // An axis on sensor Y moves the star along x; on X along y; `reversed` flips it.
        const int rotation_moves = c.rotation_axis == SensorAxis::kY ? 0 : 1;
        const double rotation_sign = c.rotation_reversed ? -1.0 : 1.0;
        const double tilt_sign = c.tilt_reversed ? -1.0 : 1.0;
        EXPECT_NEAR(by_rotation(rotation_moves), rotation_sign * std::sin(kDeg), 1e-15) << test::describe(c);
        EXPECT_NEAR(by_rotation(1 - rotation_moves), 0.0, 1e-15) << test::describe(c);
        EXPECT_NEAR(by_tilt(1 - rotation_moves), tilt_sign * std::sin(kDeg), 1e-15) << test::describe(c);
        EXPECT_NEAR(by_tilt(rotation_moves), 0.0, 1e-15) << test::describe(c);
    }
}

TEST(TurntableKinematics, mountingRotatesTheStarDirectionIntoTheSensor)
{
    TurntableConfig rolled;
    rolled.mounting_about_z_arcsec = 3600.0;
    const Eigen::Vector3d ideal = starDirectionInSensor(degrees(3.0, 2.0));
    const Eigen::Vector3d got = TurntableKinematics(rolled).starDirection(degrees(3.0, 2.0));
    EXPECT_NEAR((got - Eigen::AngleAxisd(kDeg, Eigen::Vector3d::UnitZ()) * ideal).norm(), 0.0, 1e-15);
}

TEST(TurntableKinematics, nonOrthogonalityTiltsTheInnerAxisTowardsTheOuter)
{
    // Inner rotation about u = (sin e, cos e, 0): e_z -> (cos e sin a, -sin e sin a, cos a).
    TurntableConfig leaning;
    leaning.axis_non_orthogonality_arcsec = 60.0;
    const double e = 60.0 / 3600.0 * kDeg;
    const double a = 10.0 * kDeg;
    const Eigen::Vector3d d = TurntableKinematics(leaning).starDirection(degrees(10.0, 0.0));
    EXPECT_NEAR(d.x(), std::cos(e) * std::sin(a), 1e-15);
    EXPECT_NEAR(d.y(), -std::sin(e) * std::sin(a), 1e-15);
    EXPECT_NEAR(d.z(), std::cos(a), 1e-15);
}

TEST(TurntableKinematics, inverseRecoversTheAnglesForEveryConfiguration)
{
    for (const double non_orthogonality : {0.0, 45.0}) {
        for (const TurntableConfig &c : test::allTurntableConfigs(30.0, non_orthogonality)) {
            const TurntableKinematics kinematics(c);
            for (double a = -15.0; a <= 15.0; a += 2.5) {
                for (double b = -15.0; b <= 15.0; b += 3.0) {
                    const TableAngles back = kinematics.anglesForDirection(kinematics.starDirection(degrees(a, b)));
                    ASSERT_NEAR(back.rotation.inArcseconds(), a * 3600.0, 1e-8) << test::describe(c);
                    ASSERT_NEAR(back.tilt.inArcseconds(), b * 3600.0, 1e-8) << test::describe(c);
                }
            }
        }
    }
}

TEST(TurntableKinematics, attitudeIsARotationThatCarriesTheLabStarOntoTheStarDirection)
{
    for (const double non_orthogonality : {0.0, 45.0}) {
        for (const TurntableConfig &c : test::allTurntableConfigs(30.0, non_orthogonality)) {
            const TurntableKinematics kinematics(c);
            const TableAngles angles = degrees(7.5, -4.25);
            const Eigen::Matrix3d a = kinematics.attitude(angles);
            ASSERT_NEAR((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15) << test::describe(c);
            ASSERT_NEAR(a.determinant(), 1.0, 1e-15) << test::describe(c);
            ASSERT_NEAR((a * Eigen::Vector3d::UnitZ() - kinematics.starDirection(angles)).norm(), 0.0, 1e-15)
                << test::describe(c);
        }
    }
    // The method's table with a mounting M = Rz Ry Rx: M Ry(rotation) Rx(-tilt), written out.
    TurntableConfig mounted;
    mounted.mounting_about_x_arcsec = 20.0;
    mounted.mounting_about_y_arcsec = -35.0;
    mounted.mounting_about_z_arcsec = 90.0;
    const double arcsec = std::numbers::pi / (180.0 * 3600.0);
    const Eigen::Matrix3d m = (Eigen::AngleAxisd(90.0 * arcsec, Eigen::Vector3d::UnitZ())
                               * Eigen::AngleAxisd(-35.0 * arcsec, Eigen::Vector3d::UnitY())
                               * Eigen::AngleAxisd(20.0 * arcsec, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Matrix3d expected = m
                                     * (Eigen::AngleAxisd(3.0 * kDeg, Eigen::Vector3d::UnitY())
                                        * Eigen::AngleAxisd(2.0 * kDeg, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
    EXPECT_NEAR((TurntableKinematics(mounted).attitude(degrees(3.0, -2.0)) - expected).norm(), 0.0, 1e-15);
}

TEST(TurntableKinematics, jacobianMatchesFiniteDifferences)
{
    for (const TurntableConfig &c : test::allTurntableConfigs(100.0, 200.0)) {
        const TurntableKinematics kinematics(c);
        const TableAngles at = degrees(4.0, -6.0);
        const Eigen::Matrix<double, 3, 2> j = kinematics.directionJacobian(at);
        const Angle h = Angle::radians(1e-6);
        const Eigen::Vector3d d_rotation = (kinematics.starDirection({at.rotation + h, at.tilt})
                                            - kinematics.starDirection({at.rotation - h, at.tilt})) / 2e-6;
        const Eigen::Vector3d d_tilt = (kinematics.starDirection({at.rotation, at.tilt + h})
                                        - kinematics.starDirection({at.rotation, at.tilt - h})) / 2e-6;
        EXPECT_NEAR((j.col(0) - d_rotation).norm(), 0.0, 1e-9) << test::describe(c);
        EXPECT_NEAR((j.col(1) - d_tilt).norm(), 0.0, 1e-9) << test::describe(c);
    }
}

TEST(TurntableKinematics, badConfigurationsAndDirectionsAreRejected)
{
    TurntableConfig nan_mount;
    nan_mount.mounting_about_y_arcsec = NAN;
    try {
        TurntableKinematics{nan_mount};
        FAIL() << "NaN mounting accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("mounting_about_y_arcsec"), std::string::npos);
    }
    TurntableConfig crooked;
    crooked.axis_non_orthogonality_arcsec = 10.0 * 3600.0;
    EXPECT_THROW(TurntableKinematics{crooked}, std::invalid_argument);

    const TurntableKinematics kinematics;
    EXPECT_THROW(kinematics.anglesForDirection({0.0, 0.0, -1.0}), std::invalid_argument);
    EXPECT_THROW(kinematics.anglesForDirection({0.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(kinematics.anglesForDirection({NAN, 0.0, 1.0}), std::invalid_argument);
}

} // namespace
} // namespace starbench
