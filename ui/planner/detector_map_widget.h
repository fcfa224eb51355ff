#pragma once

#include "core/geometry/camera_model.h"
#include "core/plan/plan.h"
#include "hal/api/turntable.h"

#include <QPointF>
#include <QVector>
#include <QWidget>
#include <memory>

namespace starbench::ui {

// The detector drawn to scale with its principal point, and where the nominal camera
// model puts the star for the turntable's current angles, with the trail of where it
// has been; over it, the planned positions of a plan (TE positions, the numbered HSFE
// routes, the LSFE points or grid).
class DetectorMapWidget : public QWidget {
    Q_OBJECT
public:
    explicit DetectorMapWidget(const CameraModel &camera, QWidget *parent = nullptr);
    void showTablePosition(const hal::TurntablePosition &position);
    std::optional<QPointF> starPixel() const { return star_px_; }
    // The plan drawn over the detector; null draws none.
    void showPlan(std::shared_ptr<const Plan> plan);
    const Plan *plan() const { return plan_.get(); }
    QSize sizeHint() const override { return {300, 300}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    CameraModel camera_;
    std::optional<QPointF> star_px_;
    QVector<QPointF> trail_px_;
    std::shared_ptr<const Plan> plan_;
};

} // namespace starbench::ui
