#pragma once

#include "core/plan/plan.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;

namespace starbench::ui {

class CoverageMapWidget;
class DetectorMapWidget;
class PhaseHistogramPlot;
class ThermalProfilePlot;
class PlanPreviewer;
class PlannerForm;
class PlannerModel;

// The planner: the procedure and its parameters (PlannerForm over a PlannerModel), the
// dry-run readout recomputed as they change (PlanPreviewer), and the plan drawn on the
// detector map, as an LSFE coverage heat-map and as a sub-pixel phase histogram (of every
// star step or of one HSFE route). The map also keeps the table's live star marker:
// connect the turntable's status to detectorMap().showTablePosition.
// The readout is named "plannerReadout", the route choice "plannerPhaseRoute".
class PlannerPanel : public QWidget {
    Q_OBJECT
public:
    // Throws std::invalid_argument when `instrument` is unusable.
    explicit PlannerPanel(const PlanInstrument &instrument, QWidget *parent = nullptr);

    PlannerModel &model() { return *model_; }
    PlanPreviewer &previewer() { return *previewer_; }
    DetectorMapWidget &detectorMap() { return *map_; }
    CoverageMapWidget &coverageMap() { return *coverage_; }
    PhaseHistogramPlot &phaseHistogram() { return *phases_; }
    ThermalProfilePlot &thermalProfile() { return *thermal_; }

    // The current valid parameters and procedure, or nothing while a field is invalid.
    std::optional<PlanParameters> parameters() const;
    Procedure procedure() const;
    // Loads parameters into the model and the editors.
    void setParameters(const PlanParameters &parameters);
    QString readoutText() const;

signals:
    // A new preview is shown (or none, when the parameters became invalid).
    void previewChanged();

private:
    void parametersChanged();
    void showPreview();
    void showPhases();

    PlannerModel *model_;
    PlanPreviewer *previewer_;
    PlannerForm *form_;
    QLabel *readout_;
    QLabel *busy_;
    DetectorMapWidget *map_;
    CoverageMapWidget *coverage_;
    PhaseHistogramPlot *phases_;
    ThermalProfilePlot *thermal_;
    QComboBox *phase_route_;
};

} // namespace starbench::ui
