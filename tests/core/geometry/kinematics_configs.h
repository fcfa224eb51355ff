#pragma once

#include "core/geometry/turntable_kinematics.h"

#include <string>
#include <vector>

namespace starbench::test {

// Every axis order x axis assignment x sign combination of the turntable (16), each
// with `mounting_arcsec` about all three axes and `non_orthogonality_arcsec`.
inline std::vector<TurntableConfig> allTurntableConfigs(double mounting_arcsec, double non_orthogonality_arcsec)
{
    std::vector<TurntableConfig> configs;
    for (const AxisOrder order : {AxisOrder::kRotationCarriedByTilt, AxisOrder::kTiltCarriedByRotation})
        for (const SensorAxis rotation_axis : {SensorAxis::kY, SensorAxis::kX})
            for (const bool rotation_reversed : {false, true})
                for (const bool tilt_reversed : {false, true}) {
                    TurntableConfig c;
                    c.order = order;
                    c.rotation_axis = rotation_axis;
                    c.rotation_reversed = rotation_reversed;
                    c.tilt_reversed = tilt_reversed;
                    c.mounting_about_x_arcsec = mounting_arcsec;
                    c.mounting_about_y_arcsec = -0.7 * mounting_arcsec;
                    c.mounting_about_z_arcsec = 1.3 * mounting_arcsec;
                    c.axis_non_orthogonality_arcsec = non_orthogonality_arcsec;
                    configs.push_back(c);
                }
    return configs;
}

inline std::string describe(const TurntableConfig &c)
{
    return std::string(c.order == AxisOrder::kRotationCarriedByTilt ? "rotation-on-tilt" : "tilt-on-rotation")
           + (c.rotation_axis == SensorAxis::kY ? " rot=Y" : " rot=X") + (c.rotation_reversed ? "-" : "+")
           + (c.tilt_reversed ? " tilt-" : " tilt+") + " mount " + std::to_string(c.mounting_about_x_arcsec)
           + "\" nonorth " + std::to_string(c.axis_non_orthogonality_arcsec) + "\"";
}

} // namespace starbench::test
