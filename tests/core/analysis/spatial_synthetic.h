#pragma once

// Synthetic bench data with known truth for the HSFE, LSFE and camera-estimation tests
// (and the LSFE benchmark): an LSFE grid seen through a chosen camera with an injected
// smooth distortion, and micro-stepped HSFE routes with an injected S-curve.

#include "core/analysis/camera_calibration.h"
#include "core/analysis/hsfe.h"
#include "core/analysis/lsfe.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace starbench::synthetic {

inline const CameraModel kNominalCamera = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);
inline const PixelScale kScale = PixelScale::fromFieldOfView(Angle::degrees(20.0), 2048);

inline PinholeCamera nominalPinhole()
{
    PinholeCamera camera;
    camera.focal_length_px = kNominalCamera.focalLengthPx();
    camera.principal_point_px = kNominalCamera.principalPointPx();
    return camera;
}

// A smooth pixel-domain distortion in coordinates normalised to the half width about
// the principal point, n = (p - c) / (W / 2):
//   radial: k1_px * |n|^2 * n          (barrel/pincushion, k1-like)
//   tilt:   tilt_px * n.y * n          (magnification varying along Y: a tilted focal plane)
struct SyntheticDistortion {
    double k1_px = 0.0;
    double tilt_px = 0.0;

    Eigen::Vector2d displacementPx(const Eigen::Vector2d &pixel, const Eigen::Vector2d &centre_px) const
    {
        const Eigen::Vector2d n = (pixel - centre_px) / 1024.0;
        return (k1_px * n.squaredNorm() + tilt_px * n.y()) * n;
    }
};

struct SyntheticGrid {
    std::vector<LsfeGridPosition> positions;
    std::vector<Eigen::Vector3d> table_directions;
    std::vector<Eigen::Vector2d> distorted_px;  // noise-free centroids
};

// N positions uniform over +-half_extent in rotation and tilt, M centroids each: the
// star through `truth` (camera and mounting), plus the distortion, plus Gaussian
// centroid noise of `noise_px` per axis.
inline SyntheticGrid makeGrid(int n, int m, const PinholeCamera &truth, const SyntheticDistortion &distortion,
                              double noise_px, unsigned seed, Angle half_extent = Angle::degrees(9.0))
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-half_extent.inRadians(), half_extent.inRadians());
    std::normal_distribution<double> noise(0.0, noise_px > 0.0 ? noise_px : 1.0);
    SyntheticGrid grid;
    for (int i = 0; i < n; ++i) {
        const TableAngles table{Angle::radians(angle(rng)), Angle::radians(angle(rng))};
        const Eigen::Vector3d d = starDirectionInSensor(table);
        const Eigen::Vector2d ideal = truth.project(truth.toSensor(d));
        const Eigen::Vector2d distorted = ideal + distortion.displacementPx(ideal, truth.principal_point_px);
        LsfeGridPosition position{table, {}};
        for (int j = 0; j < m; ++j) {
            const double nx = noise_px > 0.0 ? noise(rng) : 0.0;
            const double ny = noise_px > 0.0 ? noise(rng) : 0.0;
            position.centroids.push_back({distorted.x() + nx, distorted.y() + ny});
        }
        grid.positions.push_back(std::move(position));
        grid.table_directions.push_back(d);
        grid.distorted_px.push_back(distorted);
    }
    return grid;
}

// The angle error of a measured vector from a predicted one along the sensor X and Y
// axes, projected in the tangent plane at the prediction (the LSFE definition), arcsec.
inline Eigen::Vector2d tangentErrorArcsec(const Eigen::Vector3d &predicted, const Eigen::Vector3d &measured)
{
    const Eigen::Vector3d p = predicted.normalized();
    const Eigen::Vector3d e_x = (Eigen::Vector3d::UnitX() - p.x() * p).normalized();
    const Eigen::Vector3d e_y = p.cross(e_x);
    const double along = measured.dot(p);
    return Eigen::Vector2d(std::atan2(measured.dot(e_x), along), std::atan2(measured.dot(e_y), along))
           / Angle::kRadPerArcsec;
}

inline double sampleStd(const std::vector<double> &v)
{
    double mean = 0.0;
    for (double x : v)
        mean += x / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - mean) * (x - mean);
    return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

// The injected angle error of every position as seen through `camera` (noise-free
// centroids against the camera's prediction): X and Y components and the total, arcsec.
struct InjectedError {
    std::vector<double> x_arcsec, y_arcsec, total_arcsec;
};

inline InjectedError injectedError(const SyntheticGrid &grid, const PinholeCamera &camera)
{
    InjectedError out;
    for (std::size_t i = 0; i < grid.positions.size(); ++i) {
        const Eigen::Vector3d predicted = camera.toSensor(grid.table_directions[i]);
        const Eigen::Vector3d measured = camera.unproject(grid.distorted_px[i]);
        const Eigen::Vector2d e = tangentErrorArcsec(predicted, measured);
        out.x_arcsec.push_back(e.x());
        out.y_arcsec.push_back(e.y());
        out.total_arcsec.push_back(
            std::atan2(predicted.normalized().cross(measured).norm(), predicted.normalized().dot(measured))
            / Angle::kRadPerArcsec);
    }
    return out;
}

// One micro-stepped HSFE route from `start_px` along `axis`: the centroid is the
// commanded position plus an S-curve a1 sin(2 pi phase + psi1) + a2 sin(4 pi phase + psi2)
// along the axis, a linear trend (offset + slope * distance), and Gaussian noise.
struct SyntheticRouteSpec {
    RouteAxis axis = RouteAxis::X;
    Eigen::Vector2d start_px{1029.5, 1029.05};
    double step_px = 10.0 / 35.15625;  // 10" steps of a 35.156" pixel
    int steps = 320;
    double amplitude_px = 0.02;
    double phase_rad = 0.4;
    double amplitude2_px = 0.0;
    double phase2_rad = 0.0;
    double trend_offset_px = 0.0;
    double trend_slope = 0.0;  // px of error per px travelled
    double noise_px = 0.0;
    int centroids_per_step = 1;
};

inline HsfeRoute makeRoute(const SyntheticRouteSpec &spec, std::mt19937_64 &rng)
{
    std::normal_distribution<double> noise(0.0, spec.noise_px > 0.0 ? spec.noise_px : 1.0);
    const double two_pi = 2.0 * std::numbers::pi;
    HsfeRoute route{spec.axis, {}};
    const int axis = spec.axis == RouteAxis::X ? 0 : 1;
    for (int s = 0; s < spec.steps; ++s) {
        Eigen::Vector2d commanded = spec.start_px;
        commanded(axis) += s * spec.step_px;
        const double position = commanded(axis);
        const double phase = position - std::floor(position);
        const double error = spec.amplitude_px * std::sin(two_pi * phase + spec.phase_rad)
                             + spec.amplitude2_px * std::sin(2.0 * two_pi * phase + spec.phase2_rad)
                             + spec.trend_offset_px + spec.trend_slope * s * spec.step_px;
        RouteStep step{{commanded.x(), commanded.y()}, {}, 5000.0 + 300.0 * std::cos(two_pi * phase)};
        for (int c = 0; c < spec.centroids_per_step; ++c) {
            Eigen::Vector2d measured = commanded;
            measured(axis) += error;
            if (spec.noise_px > 0.0)
                measured += Eigen::Vector2d(noise(rng), noise(rng));
            step.centroids.push_back({measured.x(), measured.y()});
        }
        route.steps.push_back(std::move(step));
    }
    return route;
}

// Six routes as in the method's Fig. 3: three along Y, three along X, spread over the
// detector.
inline std::vector<HsfeRoute> makeSixRoutes(SyntheticRouteSpec spec, std::mt19937_64 &rng)
{
    std::vector<HsfeRoute> routes;
    const double starts[3] = {400.3, 1029.05, 1650.7};
    for (RouteAxis axis : {RouteAxis::Y, RouteAxis::X})
        for (double other : starts) {
            spec.axis = axis;
            spec.start_px = axis == RouteAxis::X ? Eigen::Vector2d(1029.5, other) : Eigen::Vector2d(other, 1029.5);
            routes.push_back(makeRoute(spec, rng));
        }
    return routes;
}

} // namespace starbench::synthetic
