#pragma once

#include "core/plan/plan.h"

#include <QPointF>
#include <QPainter>
#include <functional>

namespace starbench::ui {

// Draws a plan over the detector map: the TE positions (crosses), the six HSFE routes
// (lines numbered at their start), the LSFE points (dots) and, for a jittered grid, its
// cells. `to_screen` maps a detector pixel (centre coordinates) to the widget.
void paintPlanOverlay(QPainter &painter, const Plan &plan, const std::function<QPointF(QPointF)> &to_screen);

} // namespace starbench::ui
