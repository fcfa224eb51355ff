#include "core/geometry/bench_geometry.h"
#include "kinematics_configs.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace starbench {
namespace {

CameraModel distortedCamera()
{
    CameraConfig config;
    config.focal_length_mm = 31.94;
    config.pixel_pitch_um = 5.5;
    config.principal_point_px = Eigen::Vector2d(1030.2, 1015.9);
    config.distortion = {-0.25, 0.08, -0.01, 4e-4, -6e-4};
    return CameraModel::fromConfig(config);
}

// Largest |pixelForTableAngles(tableAnglesForPixel(p)) - p| over a grid with the edges.
double worstPixelRoundTripPx(const BenchGeometry &bench, int samples)
{
    const CameraModel &camera = bench.camera();
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        for (int j = 0; j < samples; ++j) {
            const Eigen::Vector2d p(-0.5 + camera.widthPx() * i / double(samples - 1),
                                    -0.5 + camera.heightPx() * j / double(samples - 1));
            const auto back = bench.pixelForTableAngles(bench.tableAnglesForPixel(p));
            if (!back)
                return INFINITY;
            worst = std::max(worst, (*back - p).norm());
        }
    }
    return worst;
}

TEST(BenchGeometry, defaultBenchGivesTodaysPixelsAndAngles)
{
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);
    const BenchGeometry bench(camera, TurntableKinematics{});
    const TableAngles angles{Angle::degrees(2.0), Angle::degrees(-1.5)};
    EXPECT_EQ(*bench.pixelForTableAngles(angles), *camera.project(starDirectionInSensor(angles)));
    const Eigen::Vector2d pixel(300.25, 1800.5);
    const TableAngles expected = tableAnglesForDirection(camera.unproject(pixel));
    const TableAngles got = bench.tableAnglesForPixel(pixel);
    EXPECT_EQ(got.rotation.inRadians(), expected.rotation.inRadians());
    EXPECT_EQ(got.tilt.inRadians(), expected.tilt.inRadians());
}

TEST(BenchGeometry, anglesForAPixelPutTheStarOnItForEveryConfiguration)
{
    for (const double mounting : {0.0, 120.0}) {
        for (const double non_orthogonality : {0.0, 90.0}) {
            for (const TurntableConfig &c : test::allTurntableConfigs(mounting, non_orthogonality)) {
                const BenchGeometry bench(distortedCamera(), TurntableKinematics(c));
                EXPECT_LT(worstPixelRoundTripPx(bench, 17), 1e-9) << test::describe(c);
            }
        }
    }
}

TEST(BenchGeometry, pinholeAndPerfectTableRoundTripOverTheDetector)
{
    const BenchGeometry bench(CameraModel::fromConfig({}), TurntableKinematics{});
    EXPECT_LT(worstPixelRoundTripPx(bench, 33), 1e-9);
}

TEST(BenchGeometry, misalignmentMovesTheStarByTheExpectedPixels)
{
    // A mounting rotation of one IFOV (35.156") about the sensor's Y axis moves the
    // on-axis star by f tan(35.156") = 0.99 px along x: a central pixel subtends
    // 1 / f = 35.52", a little more than the field's mean.
    TurntableConfig tilted;
    tilted.mounting_about_y_arcsec = 20.0 * 3600.0 / 2048.0;
    const BenchGeometry perfect(CameraModel::fromConfig({}), TurntableKinematics{});
    const BenchGeometry mounted(CameraModel::fromConfig({}), TurntableKinematics(tilted));
    const TableAngles zero{};
    const Eigen::Vector2d shift = *mounted.pixelForTableAngles(zero) - *perfect.pixelForTableAngles(zero);
    const double expected_px = perfect.camera().focalLengthPx()
                               * std::tan(tilted.mounting_about_y_arcsec * Angle::kRadPerArcsec);
    EXPECT_NEAR(shift.x(), expected_px, 1e-9);
    EXPECT_NEAR(shift.y(), 0.0, 1e-12);
    EXPECT_NEAR(shift.x(), 0.99, 0.001);
}

TEST(BenchGeometry, nonFinitePixelIsRejected)
{
    const BenchGeometry bench(CameraModel::fromConfig({}), TurntableKinematics{});
    EXPECT_THROW(bench.tableAnglesForPixel({NAN, 3.0}), std::invalid_argument);
}

} // namespace
} // namespace starbench
