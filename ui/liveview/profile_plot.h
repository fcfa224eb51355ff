#pragma once

#include <QColor>
#include <qwt_plot.h>

#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace starbench::ui {

// A small plot of one intensity profile through the star (ADU against detector pixel),
// with a vertical line at the centroid's sub-pixel position.
class ProfilePlot : public QwtPlot {
    Q_OBJECT
public:
    ProfilePlot(const QString &title, const QColor &colour, QWidget *parent = nullptr);
    // values_adu[i] is the pixel at first_px + i; no centroid hides the line.
    void showProfile(int first_px, const std::vector<double> &values_adu, std::optional<double> centroid_px);
    QSize sizeHint() const override { return {260, 130}; }
    int pointCount() const;

private:
    QwtPlotCurve *curve_;
    QwtPlotMarker *centroid_;
};

} // namespace starbench::ui
