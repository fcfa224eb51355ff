#include "core/analysis/bench_drift.h"

#include "core/analysis/line_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

DriftModel::DriftModel(std::vector<DriftVisit> visits) : visits_(std::move(visits))
{
    if (visits_.size() < 2)
        throw std::invalid_argument("drift: at least 2 reference visits are needed, got "
                                    + std::to_string(visits_.size()));
    for (std::size_t i = 0; i < visits_.size(); ++i) {
        const DriftVisit &v = visits_[i];
        if (!std::isfinite(v.time_s) || !std::isfinite(v.mean_px.x_px) || !std::isfinite(v.mean_px.y_px))
            throw std::invalid_argument("drift: reference visit " + std::to_string(i) + " is not finite");
        if (i > 0 && !(v.time_s > visits_[i - 1].time_s))
            throw std::invalid_argument("drift: reference visit " + std::to_string(i)
                                        + " is not later than the one before");
    }
}

CentroidSample DriftModel::offsetAt(double time_s) const
{
    const DriftVisit &first = visits_.front();
    auto relative = [&first](const DriftVisit &v) {
        return CentroidSample{v.mean_px.x_px - first.mean_px.x_px, v.mean_px.y_px - first.mean_px.y_px};
    };
    if (!(time_s > first.time_s))
        return {0.0, 0.0};
    if (time_s >= visits_.back().time_s)
        return relative(visits_.back());
    const auto after = std::upper_bound(visits_.begin(), visits_.end(), time_s,
                                        [](double t, const DriftVisit &v) { return t < v.time_s; });
    const DriftVisit &b = *after;
    const DriftVisit &a = *(after - 1);
    const double w = (time_s - a.time_s) / (b.time_s - a.time_s);
    const CentroidSample ra = relative(a), rb = relative(b);
    return {ra.x_px + w * (rb.x_px - ra.x_px), ra.y_px + w * (rb.y_px - ra.y_px)};
}

CentroidSample DriftModel::meanOffset(std::span<const double> times_s) const
{
    CentroidSample mean;
    if (times_s.empty())
        return mean;
    for (double t : times_s) {
        const CentroidSample o = offsetAt(t);
        mean.x_px += o.x_px;
        mean.y_px += o.y_px;
    }
    mean.x_px /= static_cast<double>(times_s.size());
    mean.y_px /= static_cast<double>(times_s.size());
    return mean;
}

DriftAxisSummary DriftModel::summary(int axis) const
{
    std::vector<double> value, hours, celsius, value_with_celsius;
    for (const DriftVisit &v : visits_) {
        const double px = axis == 0 ? v.mean_px.x_px : v.mean_px.y_px;
        value.push_back(px);
        hours.push_back(v.time_s / 3600.0);
        if (std::isfinite(v.sensor_temperature_c)) {
            celsius.push_back(v.sensor_temperature_c);
            value_with_celsius.push_back(px);
        }
    }
    DriftAxisSummary s;
    const auto [low, high] = std::minmax_element(value.begin(), value.end());
    s.span_px = *high - *low;
    s.per_hour = fitSlope(hours, value);
    s.per_celsius = fitSlope(celsius, value_with_celsius);
    return s;
}

DriftSlope fitSlope(std::span<const double> x, std::span<const double> y)
{
    if (x.size() != y.size())
        throw std::invalid_argument("drift: slope fit of series of different lengths");
    const std::size_t n = x.size();
    DriftSlope out;
    if (n < 3)
        return out;
    const LineMoments m = lineMoments(x, y);
    // A variable that does not vary (a temperature steady to the reading's last digit)
    // says nothing of the slope.
    const double x_range = *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
    if (!(m.sxx > 0.0) || !(x_range > 1e-9 * std::max(1.0, std::abs(m.mean_x))))
        return out;
    out.estimated = true;
    out.px_per_unit = m.sxy / m.sxx;
    const double ss = m.residualSumSquares(x, y, out.px_per_unit);
    out.standard_error = std::sqrt(ss / static_cast<double>(n - 2) / m.sxx);
    return out;
}

double correlation(std::span<const double> a, std::span<const double> b)
{
    if (a.size() != b.size())
        throw std::invalid_argument("drift: correlation of series of different lengths");
    const std::size_t n = a.size();
    if (n < 2)
        return 0.0;
    double ma = 0.0, mb = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        ma += a[i];
        mb += b[i];
    }
    ma /= static_cast<double>(n);
    mb /= static_cast<double>(n);
    double saa = 0.0, sbb = 0.0, sab = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
        sab += (a[i] - ma) * (b[i] - mb);
    }
    if (!(saa > 0.0) || !(sbb > 0.0))
        return 0.0;
    return sab / std::sqrt(saa * sbb);
}

} // namespace starbench
