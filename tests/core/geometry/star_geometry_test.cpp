#include "core/geometry/star_geometry.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace starbench {
namespace {

const Angle kTwentyDegrees = Angle::degrees(20.0);

TEST(StarGeometry, uniformGeometryIsSeededAndInsideTheField)
{
    const auto a = uniformStarGeometry(50, kTwentyDegrees, 42);
    const auto b = uniformStarGeometry(50, kTwentyDegrees, 42);
    const auto c = uniformStarGeometry(50, kTwentyDegrees, 43);
    ASSERT_EQ(a.size(), 50u);
    EXPECT_EQ(a[17], b[17]);
    EXPECT_NE(a[17], c[17]);
    const double half_tan = std::tan(Angle::degrees(10.0).inRadians());
    for (const auto &v : a) {
        EXPECT_NEAR(v.norm(), 1.0, 1e-12);
        EXPECT_LE(std::fabs(v.x() / v.z()), half_tan);
        EXPECT_LE(std::fabs(v.y() / v.z()), half_tan);
    }
    EXPECT_THROW(uniformStarGeometry(0, kTwentyDegrees, 1), std::invalid_argument);
    EXPECT_THROW(uniformStarGeometry(5, Angle::degrees(0.0), 1), std::invalid_argument);
}

TEST(StarGeometry, thirteenStarPatternIsTheBoresightAndTwoRingsAtTheirFractionsOfTheHalfField)
{
    const double half_tan = std::tan(Angle::degrees(10.0).inRadians());
    const auto stars = thirteenStarGeometry(kTwentyDegrees, 0.8, 0.4);
    ASSERT_EQ(stars.size(), 13u);
    EXPECT_EQ(stars[0], Eigen::Vector3d(0.0, 0.0, 1.0));
    int inner = 0;
    int outer = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Eigen::Vector3d &v : stars) {
        EXPECT_NEAR(v.norm(), 1.0, 1e-12);
        const Eigen::Vector2d tan_plane(v.x() / v.z(), v.y() / v.z());
        sum += tan_plane;
        const double largest = tan_plane.cwiseAbs().maxCoeff();
        inner += std::fabs(largest - 0.4 * half_tan) < 1e-12 ? 1 : 0;
        outer += std::fabs(largest - 0.8 * half_tan) < 1e-12 ? 1 : 0;
    }
    EXPECT_EQ(inner, 4);
    EXPECT_EQ(outer, 8);
    EXPECT_NEAR(sum.norm(), 0.0, 1e-12);
    EXPECT_THROW(thirteenStarGeometry(kTwentyDegrees, 0.4, 0.5), std::invalid_argument);
    EXPECT_THROW(thirteenStarGeometry(Angle::degrees(180.0)), std::invalid_argument);
}

} // namespace
} // namespace starbench
