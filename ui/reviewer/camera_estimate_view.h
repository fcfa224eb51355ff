#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace starbench {
struct LsfeResult;
}

namespace starbench::ui {

// The camera the LSFE errors were measured against, as the analysis estimated it from the
// grid: every estimate with its standard error, which parameters were held (the principal
// point when the grid cannot separate it from the mounting rotation) and why, the largest
// correlations between the estimates and the normal matrix's condition number. Read-only;
// SessionView shows it in its "Camera" tab.
class CameraEstimateView : public QWidget {
    Q_OBJECT
public:
    explicit CameraEstimateView(QWidget *parent = nullptr);

    // nullptr, or an LSFE that did not estimate the camera, shows why there is nothing.
    void setLsfe(const LsfeResult *lsfe);

    QTableWidget &parameters() { return *parameters_; }
    QTableWidget &correlations() { return *correlations_; }
    QString summaryText() const;

private:
    QLabel *summary_;
    QTableWidget *parameters_;
    QTableWidget *correlations_;
};

// The translated name of a calibration parameter ("focal_length" -> "Focal length").
QString calibrationParameterName(const std::string &name);

} // namespace starbench::ui
