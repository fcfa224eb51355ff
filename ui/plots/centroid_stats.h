#pragma once

#include <QVector>

namespace starbench::ui {

// The spread of a centroid trace as PHD2's guiding graph reports it: the RMS of x and of
// y about their own means, and the total sqrt(rms_x^2 + rms_y^2), in the unit of the
// values. All 0 for fewer than two points.
struct CentroidRms {
    double x = 0.0;
    double y = 0.0;
    double total = 0.0;
    int points = 0;
};

CentroidRms centroidRms(const QVector<double> &x, const QVector<double> &y);

} // namespace starbench::ui
