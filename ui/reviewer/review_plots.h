#pragma once

#include "ui/reviewer/session_review.h"

#include <QString>
#include <functional>
#include <memory>
#include <vector>

class QwtPlot;

namespace starbench::ui {

// One plot the reviewer can draw of a session: a title and the ui/plots builder that
// fills a QwtPlot (on the UI thread). The builder keeps the session alive.
struct ReviewPlot {
    QString title;
    std::function<void(QwtPlot &)> build;
};

// Every plot the session's data allows, in report order: TE sigma map (total, X, Y),
// sigma per position and deviation scatter; the static TE's attitude series; HSFE
// residuals, energy and S-curves; LSFE surface (total, X, Y), residual map and error
// vectors; sensitivity's detection and NEA against magnitude; the environment trends. A
// part the session did not run has none.
std::vector<ReviewPlot> reviewPlots(const std::shared_ptr<const ReviewedSession> &session);

} // namespace starbench::ui
