#include "ui/reviewer/camera_estimate_view.h"

#include "core/analysis/lsfe.h"
#include "ui/report/report_format.h"
#include "ui/reviewer/review_table.h"

#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace starbench::ui {

QString calibrationParameterName(const std::string &name)
{
    if (name == "focal_length")
        return CameraEstimateView::tr("Focal length");
    if (name == "principal_point_x")
        return CameraEstimateView::tr("Principal point x");
    if (name == "principal_point_y")
        return CameraEstimateView::tr("Principal point y");
    if (name == "rotation_x")
        return CameraEstimateView::tr("Mounting rotation about X");
    if (name == "rotation_y")
        return CameraEstimateView::tr("Mounting rotation about Y");
    if (name == "rotation_z")
        return CameraEstimateView::tr("Mounting rotation about Z");
    return QString::fromStdString(name);
}

CameraEstimateView::CameraEstimateView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("cameraSummary"));
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    parameters_ = makeReviewTable({tr("Parameter"), tr("Estimate"), tr("Standard error"), tr("Unit")}, this,
                            QStringLiteral("cameraParameters"));
    layout->addWidget(parameters_, 2);
    layout->addWidget(new QLabel(tr("Largest correlations between the estimates"), this));
    correlations_ = makeReviewTable({tr("Parameter"), tr("Parameter"), tr("Correlation")}, this,
                              QStringLiteral("cameraCorrelations"));
    layout->addWidget(correlations_, 1);
    setLsfe(nullptr);
}

QString CameraEstimateView::summaryText() const { return summary_->text(); }

void CameraEstimateView::setLsfe(const LsfeResult *lsfe)
{
    parameters_->setRowCount(0);
    correlations_->setRowCount(0);
    if (!lsfe) {
        summary_->setText(tr("No LSFE in this session's analysis: no camera was estimated."));
        return;
    }
    if (!lsfe->calibration) {
        summary_->setText(tr("The LSFE used the nominal camera as mounted (lsfe.estimate_camera=false)."));
        return;
    }
    const CameraCalibration &c = *lsfe->calibration;
    const ParameterCorrelation &why = c.principal_point_rotation_correlation;
    const QString pair = tr("%1 with %2 %3")
                             .arg(calibrationParameterName(why.first), calibrationParameterName(why.second),
                                  formatNumber(why.correlation, 5));
    QString principal;
    if (c.principal_point_estimated)
        principal = tr("The principal point was estimated (lsfe.principal_point=%1; the grid separates it from the "
                       "mounting rotation: %2).")
                        .arg(QString::fromLatin1(principalPointModeName(c.principal_point_mode)), pair);
    else
        principal = tr("The principal point was held at (%1, %2) px (lsfe.principal_point=%3): the grid cannot "
                       "separate it from the mounting rotation (%4), which takes up a constant offset instead.")
                        .arg(formatNumber(c.estimated.principal_point_px.x(), 3),
                             formatNumber(c.estimated.principal_point_px.y(), 3),
                             QString::fromLatin1(principalPointModeName(c.principal_point_mode)), pair);
    summary_->setText(tr("Camera estimated from the LSFE grid in %1 iterations; residual RMS %2 px before, %3 px "
                         "after; condition number of the normal matrix %4. %5")
                          .arg(c.iterations)
                          .arg(formatNumber(c.rms_residual_before_px, 4), formatNumber(c.rms_residual_after_px, 4),
                               formatNumber(c.normal_matrix_condition_number, 1), principal));
    parameters_->setRowCount(static_cast<int>(c.parameters.size()));
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
        const CalibrationParameter &p = c.parameters[i];
        setReviewTableRow(parameters_, static_cast<int>(i),
               {calibrationParameterName(p.name), formatNumber(p.value, 4), formatNumber(p.std_error, 4),
                p.unit == "px" ? tr("px") : tr("arcsec")});
    }
    correlations_->setRowCount(static_cast<int>(c.largest_correlations.size()));
    for (std::size_t i = 0; i < c.largest_correlations.size(); ++i) {
        const ParameterCorrelation &r = c.largest_correlations[i];
        setReviewTableRow(correlations_, static_cast<int>(i),
               {calibrationParameterName(r.first), calibrationParameterName(r.second), formatNumber(r.correlation, 5)});
    }
}

} // namespace starbench::ui
