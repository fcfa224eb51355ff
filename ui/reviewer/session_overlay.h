#pragma once

#include "ui/reviewer/session_review.h"

#include <QString>
#include <QVector>
#include <memory>
#include <vector>

class QwtPlot;

namespace starbench::ui {

// One curve of a session that the side-by-side view lays over the other session's: the
// plot it belongs to (its title and axes) and its points.
struct OverlaySeries {
    QString plot;     // "TE sigma per position", ...: the two sessions' curves of one title share axes
    QString x_title;
    QString y_title;
    QVector<double> x;
    QVector<double> y;
};

// The curves of a session that another session's can be read against on the same axes, in
// report order: the TE sigma per position (arcsec), the static TE's detrended attitude error
// per axis, the HSFE fitted S-curve per axis, the LSFE residual per position (total) and the
// lab temperature since the first reading. A part the session did not run gives none.
std::vector<OverlaySeries> overlaySeriesOf(const ReviewedSession &session);

// One plot over both sessions: the titles both have, in A's order, each with A's and B's
// series (a title only one session has is left out).
struct OverlayPlot {
    QString title;
    OverlaySeries a;
    OverlaySeries b;
};
std::vector<OverlayPlot> overlayPlots(const ReviewedSession &a, const ReviewedSession &b);

// Draws A and B on the same axes, in two colours, with a legend naming each (`label_a`,
// `label_b`: "A: SN-1"). Throws std::invalid_argument when a series' x and y differ in size.
void buildOverlayPlot(QwtPlot &plot, const OverlayPlot &overlay, const QString &label_a, const QString &label_b);

} // namespace starbench::ui
