#pragma once

#include "ui/planner/plan_statistics.h"

#include <QWidget>

namespace starbench::ui {

// The LSFE coverage as a heat-map: one colour cell per detector cell, dark for no point,
// bright for the most; the count written in each cell when there is room.
class CoverageMapWidget : public QWidget {
    Q_OBJECT
public:
    explicit CoverageMapWidget(QWidget *parent = nullptr);
    void showCoverage(const CoverageGrid &grid);
    const CoverageGrid &coverage() const { return grid_; }
    QSize sizeHint() const override { return {300, 300}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    CoverageGrid grid_;
};

} // namespace starbench::ui
