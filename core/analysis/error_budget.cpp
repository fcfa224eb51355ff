#include "core/analysis/error_budget.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

Angle rootSumSquare(std::initializer_list<Angle> terms)
{
    double sum_sq_rad2 = 0.0;
    for (Angle term : terms)
        sum_sq_rad2 += term.inRadians() * term.inRadians();
    return Angle::radians(std::sqrt(sum_sq_rad2));
}

Angle scaleToStarCount(Angle single_star_error, int star_count)
{
    if (star_count < 1)
        throw std::invalid_argument("star count must be at least 1, got "
                                    + std::to_string(star_count));
    return single_star_error / std::sqrt(static_cast<double>(star_count));
}

AxisErrors scaleToStarCount(AxisErrors single_star_error, int star_count)
{
    return {scaleToStarCount(single_star_error.x, star_count),
            scaleToStarCount(single_star_error.y, star_count)};
}

AxisErrors combineSingleStar(AxisErrors temporal, AxisErrors high_spatial, AxisErrors low_spatial)
{
    return {rootSumSquare({temporal.x, high_spatial.x, low_spatial.x}),
            rootSumSquare({temporal.y, high_spatial.y, low_spatial.y})};
}

} // namespace starbench
