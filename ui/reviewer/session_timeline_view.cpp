#include "ui/reviewer/session_timeline_view.h"

#include "ui/report/report_format.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

constexpr int kLaneNameWidthPx = 70;
constexpr int kAxisHeightPx = 28;
constexpr int kMarginPx = 6;
constexpr double kShortestViewS = 0.01;

QColor fillOf(const TimelineItem &item)
{
    switch (item.tone) {
    case TimelineTone::Error:
        return QColor(0xd0, 0x30, 0x30);
    case TimelineTone::Warning:
        return QColor(0xe0, 0x90, 0x20);
    case TimelineTone::Normal:
        break;
    }
    switch (item.lane) {
    case TimelineLane::Parts:
        return QColor(0x5a, 0x7d, 0xb8);
    case TimelineLane::Steps:
        return QColor(0x4f, 0xa0, 0x6a);
    case TimelineLane::Pauses:
        return QColor(0x90, 0x90, 0x90);
    case TimelineLane::Lab:
        return QColor(0x30, 0x90, 0xb0);
    case TimelineLane::Faults:
    case TimelineLane::Events:
        break;
    }
    return QColor(0x50, 0x50, 0x60);
}

// 1, 2 or 5 times a power of ten: about `wanted` divisions over `span_s`.
double tickStepS(double span_s, int wanted)
{
    const double raw = span_s / std::max(1, wanted);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= raw)
            return m * power;
    return 10.0 * power;
}

} // namespace

TimelineCanvas::TimelineCanvas(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("timelineCanvas"));
    setMouseTracking(false);
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void TimelineCanvas::setTimeline(const SessionTimeline &timeline)
{
    timeline_ = timeline;
    selected_ = -1;
    showAll();
}

void TimelineCanvas::select(int index)
{
    selected_ = index >= 0 && index < static_cast<int>(timeline_.items().size()) ? index : -1;
    update();
    emit itemSelected(selected_);
}

void TimelineCanvas::showRange(double start_s, double end_s)
{
    if (!(end_s - start_s >= kShortestViewS))
        end_s = start_s + kShortestViewS;
    view_start_s_ = start_s;
    view_end_s_ = end_s;
    update();
}

void TimelineCanvas::showAll()
{
    const double span_s = std::max(timeline_.endS() - timeline_.startS(), 1.0);
    showRange(timeline_.startS() - 0.02 * span_s, timeline_.startS() + 1.02 * span_s);
}

void TimelineCanvas::zoomBy(double factor, double about_s)
{
    if (!(factor > 0.0))
        return;
    showRange(about_s - (about_s - view_start_s_) / factor, about_s + (view_end_s_ - about_s) / factor);
}

QRect TimelineCanvas::plotArea() const
{
    return QRect(kLaneNameWidthPx, kMarginPx, std::max(1, width() - kLaneNameWidthPx - kMarginPx),
                 std::max(kTimelineLaneCount, height() - kAxisHeightPx - kMarginPx));
}

QRect TimelineCanvas::laneBand(TimelineLane lane) const
{
    const QRect area = plotArea();
    const int index = static_cast<int>(lane);
    const int top = area.top() + area.height() * index / kTimelineLaneCount;
    const int bottom = area.top() + area.height() * (index + 1) / kTimelineLaneCount;
    return QRect(area.left(), top, area.width(), bottom - top);
}

int TimelineCanvas::laneAt(int y) const
{
    const QRect area = plotArea();
    if (y < area.top() || y > area.bottom())
        return -1;
    return std::clamp((y - area.top()) * kTimelineLaneCount / area.height(), 0, kTimelineLaneCount - 1);
}

double TimelineCanvas::timeAt(int x) const
{
    const QRect area = plotArea();
    return view_start_s_ + (x - area.left()) * (view_end_s_ - view_start_s_) / area.width();
}

int TimelineCanvas::xOf(double time_s) const
{
    const QRect area = plotArea();
    const double x = area.left() + (time_s - view_start_s_) * area.width() / (view_end_s_ - view_start_s_);
    return static_cast<int>(std::lround(std::clamp(x, -1e6, 1e6)));
}

QRect TimelineCanvas::itemRect(int index) const
{
    if (index < 0 || index >= static_cast<int>(timeline_.items().size()))
        return {};
    const TimelineItem &item = timeline_.items()[static_cast<std::size_t>(index)];
    const QRect band = laneBand(item.lane).adjusted(0, 3, 0, -3);
    if (item.isInstant()) {
        const int x = xOf(item.start_s);
        return QRect(x - 2, band.top(), 5, band.height());
    }
    const int left = xOf(item.start_s);
    const int right = std::max(left + 3, xOf(item.end_s));
    return QRect(left, band.top(), right - left, band.height());
}

void TimelineCanvas::drawAxis(QPainter &painter) const
{
    const QRect area = plotArea();
    painter.setPen(palette().color(QPalette::Text));
    painter.drawLine(area.bottomLeft(), area.bottomRight());
    const double step_s = tickStepS(view_end_s_ - view_start_s_, std::max(2, area.width() / 90));
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step_s))));
    for (double t = std::ceil(view_start_s_ / step_s) * step_s; t <= view_end_s_; t += step_s) {
        const int x = xOf(t);
        painter.setPen(QColor(0xd8, 0xd8, 0xd8));
        painter.drawLine(x, area.top(), x, area.bottom());
        painter.setPen(palette().color(QPalette::Text));
        painter.drawLine(x, area.bottom(), x, area.bottom() + 4);
        painter.drawText(QRect(x - 45, area.bottom() + 5, 90, kAxisHeightPx - 8), Qt::AlignHCenter | Qt::AlignTop,
                         formatNumber(t, decimals));
    }
    painter.drawText(QRect(0, area.bottom() + 5, kLaneNameWidthPx - 4, kAxisHeightPx - 8), Qt::AlignRight | Qt::AlignTop,
                     tr("bench s"));
}

void TimelineCanvas::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QRect area = plotArea();
    for (int lane = 0; lane < kTimelineLaneCount; ++lane) {
        const QRect band = laneBand(static_cast<TimelineLane>(lane));
        if (lane % 2 == 1)
            painter.fillRect(band, palette().color(QPalette::AlternateBase));
        painter.setPen(palette().color(QPalette::Text));
        painter.drawText(QRect(2, band.top(), kLaneNameWidthPx - 6, band.height()), Qt::AlignRight | Qt::AlignVCenter,
                         timelineLaneName(static_cast<TimelineLane>(lane)));
    }
    drawAxis(painter);
    painter.setClipRect(area);
    const auto &items = timeline_.items();
    for (int i = 0; i < static_cast<int>(items.size()); ++i) {
        const QRect r = itemRect(i);
        if (r.right() < area.left() || r.left() > area.right())
            continue;
        const TimelineItem &item = items[static_cast<std::size_t>(i)];
        painter.fillRect(r, fillOf(item));
        if (!item.isInstant() && r.width() > painter.fontMetrics().horizontalAdvance(item.label) + 6) {
            painter.setPen(Qt::white);
            painter.drawText(r, Qt::AlignCenter, item.label);
        }
    }
    if (selected_ >= 0) {
        painter.setPen(QPen(palette().color(QPalette::Highlight), 2));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(itemRect(selected_).adjusted(-2, -2, 2, 2));
    }
}

void TimelineCanvas::wheelEvent(QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0.0)
        zoomBy(std::pow(1.25, notches), timeAt(static_cast<int>(event->position().x())));
    event->accept();
}

void TimelineCanvas::mousePressEvent(QMouseEvent *event)
{
    press_at_ = event->position().toPoint();
    press_start_s_ = view_start_s_;
    dragged_ = false;
}

void TimelineCanvas::mouseMoveEvent(QMouseEvent *event)
{
    if (!(event->buttons() & Qt::LeftButton))
        return;
    const int dx = event->position().toPoint().x() - press_at_.x();
    if (std::abs(dx) < 4 && !dragged_)
        return;
    dragged_ = true;
    const double span_s = view_end_s_ - view_start_s_;
    const double shift_s = -dx * span_s / plotArea().width();
    showRange(press_start_s_ + shift_s, press_start_s_ + shift_s + span_s);
}

void TimelineCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (dragged_)
        return;
    const QPoint at = event->position().toPoint();
    const int lane = laneAt(at.y());
    if (lane < 0) {
        select(-1);
        return;
    }
    const double tolerance_s = 4.0 * (view_end_s_ - view_start_s_) / plotArea().width();
    select(timeline_.itemAt(static_cast<TimelineLane>(lane), timeAt(at.x()), tolerance_s));
}

void TimelineCanvas::mouseDoubleClickEvent(QMouseEvent *)
{
    showAll();
}

SessionTimelineView::SessionTimelineView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    auto *top = new QHBoxLayout;
    auto *hint = new QLabel(tr("Wheel: zoom about the pointer. Drag: pan. Double click: the whole session. "
                               "Click an item for its detail."),
                            this);
    hint->setWordWrap(true);
    top->addWidget(hint, 1);
    auto *fit = new QPushButton(tr("Whole session"), this);
    fit->setObjectName(QStringLiteral("timelineShowAll"));
    top->addWidget(fit);
    layout->addLayout(top);
    canvas_ = new TimelineCanvas(this);
    layout->addWidget(canvas_, 1);
    detail_ = new QLabel(this);
    detail_->setObjectName(QStringLiteral("timelineDetail"));
    detail_->setWordWrap(true);
    detail_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    detail_->setMinimumHeight(detail_->fontMetrics().lineSpacing() * 3);
    detail_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    layout->addWidget(detail_);
    connect(fit, &QPushButton::clicked, canvas_, &TimelineCanvas::showAll);
    connect(canvas_, &TimelineCanvas::itemSelected, this, [this](int index) {
        if (index < 0)
            detail_->setText(tr("Nothing selected."));
        else
            detail_->setText(canvas_->timeline().items()[static_cast<std::size_t>(index)].detail);
    });
    detail_->setText(tr("Nothing selected."));
}

void SessionTimelineView::setTimeline(const SessionTimeline &timeline)
{
    canvas_->setTimeline(timeline);
    detail_->setText(timeline.empty() ? tr("This session recorded nothing on its timeline.") : tr("Nothing selected."));
}

QString SessionTimelineView::detailText() const
{
    return detail_->text();
}

} // namespace starbench::ui
