#include "ui/planner/plan_overlay.h"

#include "core/plan/plan_geometry.h"
#include "core/plan/sampling.h"

#include <QMap>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

struct RouteEnds {
    QPointF first;
    QPointF last;
};

void paintJitteredGrid(QPainter &painter, const Plan &plan, const std::function<QPointF(QPointF)> &to_screen)
{
    const LsfeParameters &lsfe = plan.parameters.lsfe;
    const PixelBox box = centralRegion(plan.instrument.width_px, plan.instrument.height_px, lsfe.region_fraction);
    const std::vector<int> columns = jitteredGridColumnsPerRow(lsfe.positions, box.widthPx(), box.heightPx());
    const double row_height_px = box.heightPx() / static_cast<double>(columns.size());
    painter.setPen(QPen(QColor(120, 220, 140, 60), 0));
    for (std::size_t row = 0; row < columns.size(); ++row) {
        const double top_px = box.min_y_px + static_cast<double>(row) * row_height_px;
        const double bottom_px = top_px + row_height_px;
        painter.drawLine(to_screen({box.min_x_px, top_px}), to_screen({box.max_x_px, top_px}));
        const double cell_width_px = box.widthPx() / columns[row];
        for (int c = 0; c <= columns[row]; ++c) {
            const double x_px = box.min_x_px + c * cell_width_px;
            painter.drawLine(to_screen({x_px, top_px}), to_screen({x_px, bottom_px}));
        }
    }
    painter.drawLine(to_screen({box.min_x_px, box.max_y_px}), to_screen({box.max_x_px, box.max_y_px}));
}

// The rate profile: each sweep as the star's path over the detector, from where the sweep
// starts to where it ends, its width growing with the rate (the faster, the wider), an
// arrow head for its direction.
void paintRateSweep(QPainter &painter, const Plan &plan, const PlanStep &step,
                    const std::function<QPointF(QPointF)> &to_screen)
{
    const PlanGeometry geometry(plan.instrument);
    const std::optional<SpotPixel> from = geometry.pixelForTarget(step.target);
    const std::optional<SpotPixel> to = geometry.pixelForTarget(step.sweep_end);
    if (!from || !to)
        return;
    double fastest = step.rate_deg_s;
    for (double r : plan.parameters.rate.rates_deg_s)
        fastest = std::max(fastest, r);
    const double width = 1.0 + 4.0 * std::sqrt(step.rate_deg_s / fastest);
    painter.setPen(QPen(QColor(170, 140, 255, 140), width, Qt::SolidLine, Qt::RoundCap));
    const QPointF a = to_screen({from->x_px, from->y_px});
    const QPointF b = to_screen({to->x_px, to->y_px});
    painter.drawLine(a, b);
    const QPointF d = b - a;
    const double length = std::hypot(d.x(), d.y());
    if (length < 1.0)
        return;
    const QPointF u = d / length;
    const QPointF n(-u.y(), u.x());
    painter.drawLine(b, b - 8.0 * u + 4.0 * n);
    painter.drawLine(b, b - 8.0 * u - 4.0 * n);
}

} // namespace

void paintPlanOverlay(QPainter &painter, const Plan &plan, const std::function<QPointF(QPointF)> &to_screen)
{
    painter.save();
    bool has_lsfe = false;
    QMap<int, RouteEnds> routes;
    for (const PlanStep &step : plan.steps) {
        if (step.kind != StepKind::StarCaptures)
            continue;
        const QPointF pixel(step.expected_x_px, step.expected_y_px);
        const QPointF at = to_screen(pixel);
        if (step.drift_reference) {
            // The drift reference: one place, revisited; a diamond.
            painter.setPen(QPen(QColor(255, 210, 80), 1.5));
            painter.drawPolygon(QPolygonF({at + QPointF(0, -5), at + QPointF(5, 0), at + QPointF(0, 5), at + QPointF(-5, 0)}));
            continue;
        }
        switch (step.part) {
        case Procedure::TeSingle:
            painter.setPen(QPen(QColor(90, 200, 255), 1.2));
            painter.drawLine(at - QPointF(3, 3), at + QPointF(3, 3));
            painter.drawLine(at - QPointF(3, -3), at + QPointF(3, -3));
            break;
        case Procedure::Lsfe:
            has_lsfe = true;
            painter.setPen(QPen(QColor(120, 220, 140, 170), 1.5));
            painter.drawPoint(at);
            break;
        case Procedure::Sensitivity: {
            // The magnitude ladder at its position: one ring per rung, the brightest
            // outermost, fading as the star dims.
            const SensitivityParameters &ladder = plan.parameters.sensitivity;
            const double rung = std::max(0.0, (step.star_magnitude - ladder.magnitude_min) / ladder.magnitude_step);
            const double rungs = std::max(1.0, (ladder.magnitude_max - ladder.magnitude_min) / ladder.magnitude_step);
            const double fade = 1.0 - 0.8 * std::min(rung / rungs, 1.0);
            painter.setPen(QPen(QColor(255, 150, 60, static_cast<int>(std::lround(255.0 * fade))), 1.2));
            const double radius = 3.0 + 1.5 * (rungs - std::min(rung, rungs));
            painter.drawEllipse(at, radius, radius);
            break;
        }
        case Procedure::Rate:
            if (step.hasRate())
                paintRateSweep(painter, plan, step, to_screen);
            break;
        case Procedure::Hsfe: {
            auto it = routes.find(step.route_id);
            if (it == routes.end())
                routes.insert(step.route_id, {pixel, pixel});
            else
                it->last = pixel;
            break;
        }
        default:
            break;
        }
    }
    if (has_lsfe && plan.parameters.lsfe.jittered_grid)
        paintJitteredGrid(painter, plan, to_screen);
    for (auto it = routes.cbegin(); it != routes.cend(); ++it) {
        const QPointF start = to_screen(it->first);
        const QPointF end = to_screen(it->last);
        painter.setPen(QPen(QColor(255, 120, 200), 2.5));
        painter.drawLine(start, end);
        painter.drawEllipse(start, 2.5, 2.5);
        painter.setPen(QColor(255, 170, 220));
        painter.drawText(start + QPointF(-12, -4), QString::number(it.key()));
    }
    painter.restore();
}

} // namespace starbench::ui
