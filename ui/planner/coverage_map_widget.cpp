#include "ui/planner/coverage_map_widget.h"

#include <QPainter>
#include <algorithm>

namespace starbench::ui {
namespace {
// Dark blue through green to yellow, for a fraction in [0, 1].
QColor heatColour(double fraction)
{
    const double f = std::clamp(fraction, 0.0, 1.0);
    return QColor::fromHsvF(static_cast<float>(0.66 - 0.5 * f), 0.85f, static_cast<float>(0.25 + 0.75 * f));
}
} // namespace

CoverageMapWidget::CoverageMapWidget(QWidget *parent) : QWidget(parent)
{
    setMinimumSize(200, 200);
}

void CoverageMapWidget::showCoverage(const CoverageGrid &grid)
{
    grid_ = grid;
    update();
}

void CoverageMapWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const double margin = 24.0;
    if (grid_.columns == 0 || grid_.total() == 0) {
        p.setPen(palette().text().color());
        p.drawText(rect(), Qt::AlignCenter, tr("no LSFE points in this plan"));
        return;
    }
    const double side = std::min(width(), height()) - 2 * margin;
    const double cell_w = side / grid_.columns;
    const double cell_h = side / grid_.rows;
    const int maximum = std::max(grid_.maximum(), 1);
    const bool room_for_text = cell_w >= 18.0 && cell_h >= 12.0;
    for (int row = 0; row < grid_.rows; ++row) {
        for (int column = 0; column < grid_.columns; ++column) {
            const QRectF cell(margin + column * cell_w, margin + row * cell_h, cell_w, cell_h);
            const int count = grid_.count(column, row);
            p.fillRect(cell, heatColour(static_cast<double>(count) / maximum));
            if (room_for_text) {
                p.setPen(Qt::white);
                p.drawText(cell, Qt::AlignCenter, QString::number(count));
            }
        }
    }
    p.setPen(palette().text().color());
    p.drawText(QRectF(margin, 2, side, margin - 4), Qt::AlignLeft | Qt::AlignVCenter,
               tr("LSFE points per cell (%1 × %2 cells): %3 to %4")
                   .arg(grid_.columns)
                   .arg(grid_.rows)
                   .arg(*std::min_element(grid_.counts.begin(), grid_.counts.end()))
                   .arg(grid_.maximum()));
}

} // namespace starbench::ui
