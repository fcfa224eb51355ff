#include "core/analysis/static_temporal_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starbench {
namespace {

// A roll-free series that rotates only about the sensor's X axis moves the boresight
// along Y: in the method's sense it is a Y error, with nothing along X.
TEST(BoresightAxes, aRotationAboutXIsAnErrorAlongY)
{
    std::vector<double> time_s;
    std::vector<AttitudeError> errors;
    for (int i = 0; i < 200; ++i) {
        time_s.push_back(0.2 * i);
        errors.push_back({Angle::arcseconds(0.3 * std::sin(1.7 * i)), Angle::arcseconds(0.0), Angle::arcseconds(0.0)});
    }
    StaticTemporalError te = staticTemporalErrorFromErrors(time_s, errors);
    EXPECT_GT(te.x.sigma_arcsec, 0.1);
    EXPECT_LT(te.y.sigma_arcsec, 1e-12);
    toBoresightAxes(te);
    EXPECT_LT(te.x.sigma_arcsec, 1e-12);
    EXPECT_GT(te.y.sigma_arcsec, 0.1);
    EXPECT_EQ(te.errors[0].x.inArcseconds(), errors[0].x.inArcseconds());  // the rotations stay as they were
}

} // namespace
} // namespace starbench
