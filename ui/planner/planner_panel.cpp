#include "ui/planner/planner_panel.h"

#include "core/geometry/camera_model.h"
#include "ui/planner/coverage_map_widget.h"
#include "ui/planner/detector_map_widget.h"
#include "ui/planner/phase_histogram_plot.h"
#include "ui/planner/thermal_profile_plot.h"
#include "ui/planner/plan_previewer.h"
#include "ui/planner/planner_form.h"
#include "ui/planner/planner_model.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>

namespace starbench::ui {
namespace {
constexpr int kPhaseBins = 24;  // phases k/3, k/4, k/6 and k/8 each fall on a bin centre
constexpr int kHsfeRoutes = 6;
} // namespace

PlannerPanel::PlannerPanel(const PlanInstrument &instrument, QWidget *parent) : QWidget(parent)
{
    model_ = new PlannerModel(instrument, this);
    previewer_ = new PlanPreviewer(this);
    form_ = new PlannerForm(*model_, this);

    auto *scroll = new QScrollArea(this);
    scroll->setWidget(form_);
    scroll->setWidgetResizable(true);
    readout_ = new QLabel(this);
    readout_->setObjectName(QStringLiteral("plannerReadout"));
    readout_->setWordWrap(true);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    busy_ = new QLabel(tr("computing the plan…"), this);
    busy_->setObjectName(QStringLiteral("plannerBusy"));
    busy_->hide();
    auto *left = new QVBoxLayout;
    left->addWidget(scroll, 1);
    left->addWidget(busy_);
    left->addWidget(readout_);

    const CameraModel camera =
        CameraModel::fromFieldOfView(Angle::degrees(instrument.field_of_view_deg), instrument.width_px, instrument.height_px);
    map_ = new DetectorMapWidget(camera, this);
    map_->setObjectName(QStringLiteral("plannerDetectorMap"));
    coverage_ = new CoverageMapWidget(this);
    phases_ = new PhaseHistogramPlot(this);
    phase_route_ = new QComboBox(this);
    phase_route_->setObjectName(QStringLiteral("plannerPhaseRoute"));
    phase_route_->addItem(tr("every star step"), 0);
    for (int route = 1; route <= kHsfeRoutes; ++route)
        phase_route_->addItem(tr("HSFE route %1").arg(route), route);
    auto *phase_page = new QWidget(this);
    auto *phase_layout = new QVBoxLayout(phase_page);
    phase_layout->addWidget(phase_route_);
    phase_layout->addWidget(phases_, 1);
    auto *tabs = new QTabWidget(this);
    tabs->addTab(map_, tr("Detector"));
    tabs->addTab(coverage_, tr("LSFE coverage"));
    tabs->addTab(phase_page, tr("Sub-pixel phase"));
    thermal_ = new ThermalProfilePlot(this);
    thermal_->setObjectName(QStringLiteral("plannerThermalProfile"));
    tabs->addTab(thermal_, tr("Thermal profile"));

    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 2);
    layout->addWidget(tabs, 3);

    connect(model_, &PlannerModel::changed, this, &PlannerPanel::parametersChanged);
    connect(previewer_, &PlanPreviewer::previewChanged, this, &PlannerPanel::showPreview);
    connect(previewer_, &PlanPreviewer::pendingChanged, busy_, &QWidget::setVisible);
    connect(phase_route_, &QComboBox::currentIndexChanged, this, &PlannerPanel::showPhases);
    parametersChanged();
}

std::optional<PlanParameters> PlannerPanel::parameters() const
{
    return model_->validParameters();
}

Procedure PlannerPanel::procedure() const
{
    return model_->procedure();
}

void PlannerPanel::setParameters(const PlanParameters &parameters)
{
    model_->setParameters(parameters);
    form_->reload();
}

QString PlannerPanel::readoutText() const
{
    return readout_->text();
}

void PlannerPanel::parametersChanged()
{
    if (const auto parameters = model_->validParameters()) {
        previewer_->request(*parameters, model_->instrument());
        return;
    }
    // No plan is built from invalid input: the readout says why instead.
    previewer_->clear();
}

void PlannerPanel::showPreview()
{
    const auto &preview = previewer_->preview();
    if (!preview) {
        const QStringList errors = model_->errors();
        readout_->setText(errors.isEmpty() ? tr("no plan")
                                           : tr("invalid parameters:\n%1").arg(errors.join(QLatin1Char('\n'))));
        map_->showPlan(nullptr);
        coverage_->showCoverage({});
        phases_->showHistogram({});
        thermal_->showProfile({});
    } else {
        readout_->setText(dryRunSummary(*preview));
        map_->showPlan(preview->plan);
        coverage_->showCoverage(preview->coverage);
        thermal_->showProfile(preview->plan ? thermalProfileSpans(*preview->plan) : std::vector<ThermalPlateauSpan>{});
        showPhases();
    }
    emit previewChanged();
}

void PlannerPanel::showPhases()
{
    const auto &preview = previewer_->preview();
    if (!preview || !preview->plan) {
        phases_->showHistogram({});
        return;
    }
    PhaseSelection selection;
    selection.route_id = phase_route_->currentData().toInt();
    phases_->showHistogram(subPixelPhases(*preview->plan, kPhaseBins, selection));
}

} // namespace starbench::ui
