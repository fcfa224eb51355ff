#pragma once

#include "ui/reviewer/session_timeline.h"

#include <QWidget>

class QLabel;

namespace starbench::ui {

// The lanes of a SessionTimeline drawn on one bench-time axis: the wheel zooms about the
// pointer, a drag pans, a double click shows the whole session again, a click selects the
// item under the pointer (itemSelected). Only drawing and the mapping of pixels to time.
class TimelineCanvas : public QWidget {
    Q_OBJECT
public:
    explicit TimelineCanvas(QWidget *parent = nullptr);

    void setTimeline(const SessionTimeline &timeline);
    const SessionTimeline &timeline() const { return timeline_; }
    int selectedIndex() const { return selected_; }
    void select(int index);

    // The bench time shown at the left and right edges of the plot area.
    double viewStartS() const { return view_start_s_; }
    double viewEndS() const { return view_end_s_; }
    void showRange(double start_s, double end_s);
    void showAll();
    // Zooms by `factor` (> 1: in) about bench time `about_s`.
    void zoomBy(double factor, double about_s);

    // Where an item is drawn (its lane's band, at least a few pixels wide), for hit tests.
    QRect itemRect(int index) const;
    QRect plotArea() const;
    double timeAt(int x) const;
    int xOf(double time_s) const;

    QSize sizeHint() const override { return {900, 330}; }
    QSize minimumSizeHint() const override { return {360, 220}; }

signals:
    void itemSelected(int index);

protected:
    void paintEvent(QPaintEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;

private:
    QRect laneBand(TimelineLane lane) const;
    int laneAt(int y) const;
    void drawAxis(QPainter &painter) const;

    SessionTimeline timeline_;
    double view_start_s_ = 0.0;
    double view_end_s_ = 1.0;
    int selected_ = -1;
    QPoint press_at_;
    double press_start_s_ = 0.0;
    bool dragged_ = false;
};

// The reviewer's Timeline tab: the canvas, a line on how to use it and the selected item's
// detail under it.
class SessionTimelineView : public QWidget {
    Q_OBJECT
public:
    explicit SessionTimelineView(QWidget *parent = nullptr);
    void setTimeline(const SessionTimeline &timeline);
    TimelineCanvas &canvas() { return *canvas_; }
    QString detailText() const;

private:
    TimelineCanvas *canvas_;
    QLabel *detail_;
};

} // namespace starbench::ui
