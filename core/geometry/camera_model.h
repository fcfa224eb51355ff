#pragma once

#include "core/geometry/camera_config.h"
#include "core/geometry/lens_distortion.h"
#include "core/units/angle.h"
#include "core/units/pixel_scale.h"

#include <Eigen/Core>
#include <optional>

namespace starbench {

// Angles of a direction from the boresight, measured in the sensor's XZ and YZ planes:
// along_x = atan2(X, Z), along_y = atan2(Y, Z). The pinhole maps them to the pixel
// offsets f tan(along_x), f tan(along_y) from the principal point.
struct FieldAngles {
    Angle along_x;
    Angle along_y;
};

// Model of the star sensor: pixel <-> unit star vector in the sensor frame, through a
// pinhole of focal length f (px) at the principal point and Brown–Conrady distortion
// (core/geometry/lens_distortion.h) in normalised coordinates.
// Sensor frame: +Z along the boresight, +X along increasing column, +Y along
// increasing row. Pixel centres are integers; the first pixel's centre is (0, 0).
// The mounting of the sensor on the turntable is TurntableConfig's, not the camera's.
class CameraModel {
public:
    // Focal length from the full field of view across `width_px` columns:
    // f = (width / 2) / tan(FOV / 2); principal point at the detector centre.
    // Throws std::invalid_argument for a non-positive size or a FOV outside (0, 180) deg.
    static CameraModel fromFieldOfView(Angle field_of_view, int width_px, int height_px);
    // f_px = focal_length_mm / pixel_pitch_um * 1000; principal point at the centre.
    static CameraModel fromFocalLength(double focal_length_mm, double pixel_pitch_um, int width_px,
                                       int height_px);
    // The general model. Throws std::invalid_argument naming the parameter: a size,
    // FOV, focal length or pitch out of range, a principal point that is not finite,
    // or distortion coefficients that are not invertible over the whole detector.
    static CameraModel fromConfig(const CameraConfig &config);

    int widthPx() const { return width_px_; }
    int heightPx() const { return height_px_; }
    double focalLengthPx() const { return focal_length_px_; }
    Eigen::Vector2d principalPointPx() const { return principal_px_; }
    const BrownConradyDistortion &distortion() const { return distortion_; }
    // Known only when the pixel pitch was given.
    std::optional<double> pixelPitchUm() const { return pixel_pitch_um_; }
    std::optional<double> focalLengthMm() const;
    // 2 atan((width / 2) / f): the pinhole's full field across the width.
    Angle fieldOfView() const;
    // The method's pixel angle (IFOV = FOV / width, docs/METHOD-NOTES.md), for
    // converting centroid errors in px to arcsec.
    PixelScale pixelScale() const { return PixelScale::fromFieldOfView(fieldOfView(), width_px_); }

    // Where a star seen along `direction` lands (through the distortion); nothing when
    // it is behind the sensor.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d &direction) const;
    // The unit direction whose star lands on `pixel` (undistorted iteratively).
    Eigen::Vector3d unproject(const Eigen::Vector2d &pixel) const;
    bool isOnDetector(const Eigen::Vector2d &pixel) const;

    // Pixel <-> angles from the boresight, through the distortion.
    FieldAngles fieldAnglesForPixel(const Eigen::Vector2d &pixel) const;
    // Throws std::invalid_argument when an angle is not inside (-90, 90) deg.
    Eigen::Vector2d pixelForFieldAngles(const FieldAngles &angles) const;

    // Normalised ideal coordinates (X/Z, Y/Z) <-> pixel, the two halves of project().
    Eigen::Vector2d pixelForNormalised(const Eigen::Vector2d &ideal) const;
    Eigen::Vector2d normalisedForPixel(const Eigen::Vector2d &pixel) const;

private:
    CameraModel(int width_px, int height_px, double focal_length_px, Eigen::Vector2d principal_px,
                BrownConradyDistortion distortion, std::optional<double> pixel_pitch_um)
        : width_px_(width_px), height_px_(height_px), focal_length_px_(focal_length_px),
          principal_px_(principal_px), distortion_(distortion), pixel_pitch_um_(pixel_pitch_um) {}

    int width_px_;
    int height_px_;
    double focal_length_px_;
    Eigen::Vector2d principal_px_;
    BrownConradyDistortion distortion_;
    std::optional<double> pixel_pitch_um_;
};

} // namespace starbench
