// The remote star sensor sees the remote table: with the turntable (Modbus TCP) and the
// star sensor (star-sensor protocol) on one starbench-simd, moving the table moves the
// star on the sensor's frames where the simulated bench's camera model puts it.
#include "hal/sim/sim_profile.h"
#include "hal/sim/sim_world.h"
#include "remote_simd.h"

#include <QFile>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <thread>

namespace starbench::testing_support {
namespace {

// The geometry of the world simd builds from the default profile.
BenchGeometry defaultGeometry()
{
    QFile file(QStringLiteral(STARBENCH_PROFILES_DIR "/default.json"));
    if (!file.open(QIODevice::ReadOnly))
        throw std::runtime_error("cannot read the default profile");
    const hal::sim::SimWorld world(hal::sim::parseProfile(file.readAll(), "default").config);
    return world.geometry();
}

void moveAndSettle(hal::Turntable &table, const hal::TurntablePosition &target)
{
    table.moveTo(target);
    ASSERT_TRUE(table.waitUntilStopped(std::chrono::seconds(10)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!table.status().settled && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(table.status().settled);
}

struct Spot {
    Eigen::Vector2d measured;  // intensity-weighted centroid above the background
    hal::Frame frame;
};

// The star's centroid in a window around `near`.
Spot spotNear(hal::StarSensor &sensor, const Eigen::Vector2d &near)
{
    constexpr int kHalf = 24;
    const hal::Frame f = sensor.captureWindow({static_cast<int>(std::lround(near.x())) - kHalf,
                                               static_cast<int>(std::lround(near.y())) - kHalf, 2 * kHalf, 2 * kHalf});
    std::vector<std::uint16_t> sorted = f.pixels;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double background = sorted[sorted.size() / 2];
    const double peak = *std::max_element(f.pixels.begin(), f.pixels.end());
    double sum = 0.0, sx = 0.0, sy = 0.0;
    for (int y = 0; y < f.region.height; ++y)
        for (int x = 0; x < f.region.width; ++x) {
            const double v = f.pixels[static_cast<std::size_t>(y * f.region.width + x)] - background;
            if (v < 0.2 * (peak - background))
                continue;
            sum += v;
            sx += v * (f.region.x + x);
            sy += v * (f.region.y + y);
        }
    return {sum > 0.0 ? Eigen::Vector2d(sx / sum, sy / sum) : Eigen::Vector2d(-1.0, -1.0), f};
}

TEST(RemoteCoupling, movingTheModbusTableMovesTheStarOnTheRemoteSensorAsTheCameraModelSays)
{
    RemoteSimd simd;
    hal::Bench bench = simd.bench();
    const BenchGeometry geometry = defaultGeometry();
    auto predicted = [&](const hal::TurntablePosition &p) {
        return *geometry.pixelForTableAngles({Angle::degrees(p.rotation_deg), Angle::degrees(p.tilt_deg)});
    };
    const hal::TurntablePosition a{0.0, 0.0};
    const hal::TurntablePosition b{1.5, -1.0};

    moveAndSettle(*bench.turntable, a);
    const Spot at_a = spotNear(*bench.star_sensor, predicted(a));
    moveAndSettle(*bench.turntable, b);
    const Spot at_b = spotNear(*bench.star_sensor, predicted(b));

    const Eigen::Vector2d expected_shift = predicted(b) - predicted(a);
    ASSERT_GT(expected_shift.norm(), 100.0);  // a move the sensor cannot miss
    const Eigen::Vector2d shift = at_b.measured - at_a.measured;
    EXPECT_NEAR(shift.x(), expected_shift.x(), 0.5);
    EXPECT_NEAR(shift.y(), expected_shift.y(), 0.5);
    EXPECT_NEAR(at_b.measured.x(), predicted(b).x(), 1.0);
    EXPECT_NEAR(at_b.measured.y(), predicted(b).y(), 1.0);

    // The truth the frame carries is the remote table's, at mid-exposure.
    ASSERT_TRUE(at_b.frame.truth.has_value());
    EXPECT_TRUE(at_b.frame.truth->star_visible);
    EXPECT_NEAR(at_b.frame.truth->table_rotation_deg, b.rotation_deg, 0.01);
    EXPECT_NEAR(at_b.frame.truth->table_tilt_deg, b.tilt_deg, 0.01);
    const Eigen::Vector2d truth_pixel = *geometry.pixelForTableAngles(
        {Angle::degrees(at_b.frame.truth->table_rotation_deg), Angle::degrees(at_b.frame.truth->table_tilt_deg)});
    EXPECT_NEAR(at_b.frame.truth->star_x_px, truth_pixel.x(), 1e-6);
    EXPECT_NEAR(at_b.frame.truth->star_y_px, truth_pixel.y(), 1e-6);
}

} // namespace
} // namespace starbench::testing_support
