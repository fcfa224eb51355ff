#include "core/geometry/camera_model.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string invalidArgumentMessage(const CameraConfig &config)
{
    try {
        CameraModel::fromConfig(config);
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(no exception)";
}

// Largest |project(unproject(p)) - p| over a grid that includes the detector's edges.
double worstRoundTripPx(const CameraModel &camera, int samples)
{
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        for (int j = 0; j < samples; ++j) {
            const Eigen::Vector2d p(-0.5 + camera.widthPx() * i / double(samples - 1),
                                    -0.5 + camera.heightPx() * j / double(samples - 1));
            const auto back = camera.project(camera.unproject(p));
            if (!back)
                return INFINITY;
            worst = std::max(worst, (*back - p).norm());
        }
    }
    return worst;
}

TEST(CameraModel, focalLengthFromFieldOfViewAndFromMillimetresAgree)
{
    const double pitch_um = 5.5;
    const CameraModel by_fov = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);
    const double focal_mm = by_fov.focalLengthPx() * pitch_um / 1000.0;
    const CameraModel by_mm = CameraModel::fromFocalLength(focal_mm, pitch_um, 2048, 2048);
    EXPECT_NEAR(by_mm.focalLengthPx(), by_fov.focalLengthPx(), 1e-9);
    EXPECT_NEAR(by_mm.fieldOfView().inDegrees(), 20.0, 1e-12);
    EXPECT_NEAR(*by_mm.focalLengthMm(), focal_mm, 1e-12);
    EXPECT_FALSE(by_fov.focalLengthMm());

    CameraConfig fov_and_pitch;
    fov_and_pitch.pixel_pitch_um = pitch_um;
    const CameraModel derived_mm = CameraModel::fromConfig(fov_and_pitch);
    EXPECT_NEAR(*derived_mm.focalLengthMm(), focal_mm, 1e-12);
    EXPECT_EQ(derived_mm.focalLengthPx(), by_fov.focalLengthPx());
}

TEST(CameraModel, focalLengthInMillimetresWinsOverTheFieldOfView)
{
    CameraConfig config;
    config.field_of_view_deg = 10.0;
    config.focal_length_mm = 22.0;
    config.pixel_pitch_um = 11.0;
    EXPECT_DOUBLE_EQ(CameraModel::fromConfig(config).focalLengthPx(), 2000.0);
}

TEST(CameraModel, defaultConfigIsTheMethodsSensor)
{
    const CameraModel from_config = CameraModel::fromConfig({});
    const CameraModel from_fov = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);
    EXPECT_EQ(from_config.focalLengthPx(), from_fov.focalLengthPx());
    EXPECT_EQ(from_config.principalPointPx(), from_fov.principalPointPx());
    EXPECT_TRUE(from_config.distortion().isZero());
    EXPECT_NEAR(from_config.pixelScale().pixelAngle().inArcseconds(), 20.0 * 3600.0 / 2048.0, 1e-9);
}

TEST(CameraModel, invalidParametersAreRejectedByName)
{
    CameraConfig no_focal;
    no_focal.focal_length_mm = 0.0;
    no_focal.pixel_pitch_um = 5.5;
    EXPECT_NE(invalidArgumentMessage(no_focal).find("focal_length_mm"), std::string::npos);

    CameraConfig negative_pitch;
    negative_pitch.pixel_pitch_um = -5.5;
    EXPECT_NE(invalidArgumentMessage(negative_pitch).find("pixel_pitch_um"), std::string::npos);

    CameraConfig focal_without_pitch;
    focal_without_pitch.focal_length_mm = 30.0;
    EXPECT_NE(invalidArgumentMessage(focal_without_pitch).find("pixel_pitch_um"), std::string::npos);

    CameraConfig flat_fov;
    flat_fov.field_of_view_deg = 180.0;
    EXPECT_NE(invalidArgumentMessage(flat_fov).find("field of view"), std::string::npos);

    CameraConfig nan_k2;
    nan_k2.distortion.k2 = NAN;
    EXPECT_NE(invalidArgumentMessage(nan_k2).find("k2"), std::string::npos);

    CameraConfig no_pixels;
    no_pixels.width_px = 0;
    EXPECT_NE(invalidArgumentMessage(no_pixels).find("detector size"), std::string::npos);
}

TEST(CameraModel, distortionThatFoldsInsideTheDetectorIsRejected)
{
    // r (1 + k1 r^2) turns back at r^2 = 1 / (3 |k1|): r = 0.204 for k1 = -8, inside the
    // 20 deg detector's corner radius sqrt(2) tan(10 deg) = 0.249.
    CameraConfig strong_barrel;
    strong_barrel.distortion.k1 = -8.0;
    EXPECT_NE(invalidArgumentMessage(strong_barrel).find("k1"), std::string::npos);

    CameraConfig strong_tangential;
    strong_tangential.distortion.p1 = 3.0;
    EXPECT_NE(invalidArgumentMessage(strong_tangential).find("distortion"), std::string::npos);

    CameraConfig mild;
    mild.distortion.k1 = -1.0;
    EXPECT_NO_THROW(CameraModel::fromConfig(mild));
}

TEST(CameraModel, radialDistortionMovesAnEdgePixelByTheAnalyticAmount)
{
    CameraConfig config;
    config.distortion.k1 = 0.05;
    const CameraModel distorted = CameraModel::fromConfig(config);
    const CameraModel pinhole = CameraModel::fromConfig({});
    const double half_fov = 10.0 * kDeg;
    const double x = std::tan(half_fov);  // normalised coordinate of the detector's edge

    const auto edge = distorted.project({std::sin(half_fov), 0.0, std::cos(half_fov)});
    const auto ideal = pinhole.project({std::sin(half_fov), 0.0, std::cos(half_fov)});
    ASSERT_TRUE(edge && ideal);
    // x_d = x (1 + k1 x^2): the shift is f k1 x^3 = 1.59 px.
    EXPECT_NEAR(edge->x() - ideal->x(), distorted.focalLengthPx() * 0.05 * x * x * x, 1e-9);
    EXPECT_NEAR(edge->y() - ideal->y(), 0.0, 1e-12);
    EXPECT_GT(edge->x() - ideal->x(), 1.5);

    // Along the diagonal the shift is radial: f k1 r^2 (x, y) with r^2 = 2 x^2.
    const Eigen::Vector3d diagonal(x, x, 1.0);
    const Eigen::Vector2d shift = *distorted.project(diagonal) - *pinhole.project(diagonal);
    EXPECT_NEAR(shift.x(), distorted.focalLengthPx() * 0.05 * 2.0 * x * x * x, 1e-9);
    EXPECT_NEAR(shift.y(), shift.x(), 1e-9);
}

TEST(CameraModel, tangentialDistortionFollowsTheBrownConradyTerms)
{
    BrownConradyDistortion d;
    d.p1 = 2e-3;
    d.p2 = -1e-3;
    const double x = 0.1;
    const Eigen::Vector2d on_x_axis = distortNormalised(d, {x, 0.0});
    // y = 0: x_d = x + p2 (r^2 + 2 x^2) = x + 3 p2 x^2, y_d = p1 r^2.
    EXPECT_NEAR(on_x_axis.x(), x + 3.0 * d.p2 * x * x, 1e-17);
    EXPECT_NEAR(on_x_axis.y(), d.p1 * x * x, 1e-17);
    const Eigen::Vector2d back = undistortNormalised(d, on_x_axis);
    EXPECT_NEAR((back - Eigen::Vector2d(x, 0.0)).norm(), 0.0, 1e-16);
}

TEST(CameraModel, jacobianOfTheDistortionMatchesFiniteDifferences)
{
    const BrownConradyDistortion d{-0.3, 0.2, -0.1, 1e-3, -2e-3};
    const Eigen::Vector2d at(0.12, -0.07);
    const Eigen::Matrix2d analytic = distortionJacobian(d, at);
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d step = Eigen::Vector2d::Unit(k) * h;
        const Eigen::Vector2d numeric = (distortNormalised(d, at + step) - distortNormalised(d, at - step)) / (2 * h);
        EXPECT_NEAR((analytic.col(k) - numeric).norm(), 0.0, 1e-9);
    }
}

TEST(CameraModel, undistortionIsExactToANanopixelOverTheWholeField)
{
    const BrownConradyDistortion cases[] = {
        {-0.5, 0.3, -0.2, 0.0, 0.0},      // barrel
        {0.8, 0.5, 0.3, 0.0, 0.0},        // pincushion
        {-0.2, 0.05, 0.0, 2e-3, -1.5e-3}, // radial and tangential
    };
    for (const BrownConradyDistortion &d : cases) {
        CameraConfig config;
        config.distortion = d;
        config.principal_point_px = Eigen::Vector2d(1010.3, 1040.8);
        const CameraModel camera = CameraModel::fromConfig(config);
        EXPECT_LT(worstRoundTripPx(camera, 65), 1e-9) << "k1 " << d.k1 << " p1 " << d.p1;
    }
}

TEST(CameraModel, unprojectGivesUnitVectorsThroughTheDistortion)
{
    CameraConfig config;
    config.distortion.k1 = -0.3;
    const CameraModel camera = CameraModel::fromConfig(config);
    const Eigen::Vector3d corner = camera.unproject({-0.5, -0.5});
    EXPECT_NEAR(corner.norm(), 1.0, 1e-15);
    EXPECT_LT(corner.x(), 0.0);
    EXPECT_LT(corner.y(), 0.0);
}

TEST(CameraModel, pixelsConvertToArcsecondsFromTheBoresightAndBack)
{
    const CameraModel camera = CameraModel::fromConfig({});
    const Eigen::Vector2d centre = camera.principalPointPx();
    const FieldAngles at_centre = camera.fieldAnglesForPixel(centre);
    EXPECT_EQ(at_centre.along_x.inArcseconds(), 0.0);

    const Eigen::Vector2d one_degree_right = centre + Eigen::Vector2d(camera.focalLengthPx() * std::tan(kDeg), 0.0);
    EXPECT_NEAR(camera.fieldAnglesForPixel(one_degree_right).along_x.inArcseconds(), 3600.0, 1e-9);

    const FieldAngles wanted{Angle::arcseconds(-1234.5), Angle::arcseconds(20000.25)};
    const FieldAngles back = camera.fieldAnglesForPixel(camera.pixelForFieldAngles(wanted));
    EXPECT_NEAR(back.along_x.inArcseconds(), -1234.5, 1e-9);
    EXPECT_NEAR(back.along_y.inArcseconds(), 20000.25, 1e-9);
    EXPECT_THROW(camera.pixelForFieldAngles({Angle::degrees(90.0), Angle::degrees(0.0)}), std::invalid_argument);

    // The method's IFOV converts pixel errors: 20 deg / 2048 px = 35.156".
    EXPECT_NEAR(camera.pixelScale().toAngle(1.0).inArcseconds(), 35.15625, 1e-9);
}

} // namespace
} // namespace starbench
