#include "core/measure/single_star_te_run.h"

#include "core/geometry/turntable_kinematics.h"
#include "core/spots/window_centroid.h"
#include "hal/api/device_fault.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

void validate(const SingleStarTeRunConfig &c)
{
    if (c.position_count < 1)
        throw std::invalid_argument("position count must be at least 1, got " + std::to_string(c.position_count));
    if (c.captures_per_position < 2)
        throw std::invalid_argument("captures per position must be at least 2, got "
                                    + std::to_string(c.captures_per_position));
    if (c.window_px < 5 || c.acquisition_window_px < c.window_px)
        throw std::invalid_argument("centroid window must be at least 5 px and no larger than the "
                                    "acquisition window");
    if (!(c.field_fraction > 0.0 && c.field_fraction <= 1.0))
        throw std::invalid_argument("field fraction must be in (0, 1], got " + std::to_string(c.field_fraction));
}

hal::PixelWindow windowAround(double x_px, double y_px, int side)
{
    return {static_cast<int>(std::lround(x_px)) - side / 2, static_cast<int>(std::lround(y_px)) - side / 2,
            side, side};
}

ImageView16 viewOf(const hal::Frame &frame)
{
    return {frame.pixels.data(), frame.region.width, frame.region.height, frame.region.width,
            frame.region.x, frame.region.y};
}

} // namespace

SingleStarTeRunResult runSingleStarTemporalError(hal::Turntable &turntable, hal::StarSensor &sensor,
                                                 const SingleStarTeRunConfig &config,
                                                 const RunProgress &progress)
{
    validate(config);
    const hal::SensorInfo info = sensor.info();
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(info.field_of_view_deg),
                                                            info.width_px, info.height_px);
    const PixelScale scale = PixelScale::fromFieldOfView(Angle::degrees(info.field_of_view_deg), info.width_px);

    std::mt19937_64 rng(config.seed);
    const double margin = 0.5 * (1.0 - config.field_fraction);
    std::uniform_real_distribution<double> ux(margin * info.width_px, (1.0 - margin) * info.width_px - 1.0);
    std::uniform_real_distribution<double> uy(margin * info.height_px, (1.0 - margin) * info.height_px - 1.0);
    CogOptions cog;
    cog.saturation_adu = info.saturation_adu;

    SingleStarTeRunResult result;
    result.pixel_angle_arcsec = scale.pixelAngle().inArcseconds();
    for (int i = 0; i < config.position_count; ++i) {
        PositionRecord record;
        record.expected_x_px = ux(rng);
        record.expected_y_px = uy(rng);
        const TableAngles angles =
            tableAnglesForDirection(camera.unproject({record.expected_x_px, record.expected_y_px}));
        record.commanded = {angles.rotation.inDegrees(), angles.tilt.inDegrees()};
        turntable.moveTo(record.commanded);
        if (!turntable.waitUntilStopped(config.move_timeout))
            throw hal::DeviceFault("turntable did not reach position " + std::to_string(i) + " in time");

        const hal::Frame acquisition = sensor.captureWindow(
            windowAround(record.expected_x_px, record.expected_y_px, config.acquisition_window_px));
        const auto found = centroidThresholdedCog(viewOf(acquisition), cog);
        if (!found)
            throw std::invalid_argument("no star found at position " + std::to_string(i) + " near pixel ("
                                        + std::to_string(record.expected_x_px) + ", "
                                        + std::to_string(record.expected_y_px) + ")");

        const hal::PixelWindow window = windowAround(found->x_px, found->y_px, config.window_px);
        for (int k = 0; k < config.captures_per_position; ++k) {
            const hal::Frame frame = sensor.captureWindow(window);
            if (const auto spot = centroidThresholdedCog(viewOf(frame), cog))
                record.centroids.push_back({spot->x_px, spot->y_px});
            else
                ++record.lost_captures;
        }
        result.positions.push_back(std::move(record));
        if (progress)
            progress(i + 1, config.position_count);
    }

    std::vector<std::vector<CentroidSample>> series;
    series.reserve(result.positions.size());
    for (const auto &p : result.positions)
        series.push_back(p.centroids);
    result.temporal_error = temporalErrorFromPositions(series, scale);
    return result;
}

} // namespace starbench
