#pragma once

#include "ui/liveview/display_levels.h"

#include <QWidget>

namespace starbench::ui {

// The frame's histogram (counts on a log scale, so the star's few pixels show beside the
// background's many) with the black and white points as vertical lines.
class HistogramView : public QWidget {
    Q_OBJECT
public:
    explicit HistogramView(QWidget *parent = nullptr);
    void showHistogram(const FrameHistogram &histogram, const DisplayLevels &levels);
    QSize sizeHint() const override { return {320, 70}; }
    // The widget column of a value (for the tests and the lines).
    double columnOf(double value_adu) const;
    const FrameHistogram &histogram() const { return histogram_; }
    const DisplayLevels &levels() const { return levels_; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    FrameHistogram histogram_;
    DisplayLevels levels_;
};

} // namespace starbench::ui
