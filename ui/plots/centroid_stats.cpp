#include "ui/plots/centroid_stats.h"

#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

double rmsAboutMean(const QVector<double> &v, qsizetype n)
{
    double mean = 0.0;
    for (qsizetype i = 0; i < n; ++i)
        mean += v[i];
    mean /= static_cast<double>(n);
    double sum = 0.0;
    for (qsizetype i = 0; i < n; ++i)
        sum += (v[i] - mean) * (v[i] - mean);
    return std::sqrt(sum / static_cast<double>(n));
}

} // namespace

CentroidRms centroidRms(const QVector<double> &x, const QVector<double> &y)
{
    CentroidRms r;
    const qsizetype n = std::min(x.size(), y.size());
    r.points = static_cast<int>(n);
    if (n < 2)
        return r;
    r.x = rmsAboutMean(x, n);
    r.y = rmsAboutMean(y, n);
    r.total = std::hypot(r.x, r.y);
    return r;
}

} // namespace starbench::ui
