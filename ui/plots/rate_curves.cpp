#include "ui/plots/rate_curves.h"

#include <cmath>
#include <stdexcept>

namespace starbench::ui {
namespace {

void addPoint(RateSeries &series, double rate_deg_s, double value)
{
    if (!std::isfinite(value))
        return;
    series.rate_deg_s.push_back(rate_deg_s);
    series.value.push_back(value);
}

} // namespace

std::vector<RateAxisCurves> rateCurves(const RateResult &result)
{
    if (result.rates.empty())
        throw std::invalid_argument("rate plots: the result has no rates");
    std::vector<RateAxisCurves> out;
    for (const RateAtAxis &a : result.rates) {
        auto it = out.begin();
        while (it != out.end() && it->axis != a.axis)
            ++it;
        if (it == out.end()) {
            out.push_back(RateAxisCurves{a.axis, {}, {}, {}, {}});
            it = out.end() - 1;
        }
        addPoint(it->mean_lag_arcsec, a.rate_deg_s, a.mean_lag_arcsec);
        addPoint(it->noise_x_arcsec, a.rate_deg_s, a.noise_x_arcsec);
        addPoint(it->noise_y_arcsec, a.rate_deg_s, a.noise_y_arcsec);
        addPoint(it->valid_share, a.rate_deg_s, a.valid_share);
    }
    return out;
}

} // namespace starbench::ui
