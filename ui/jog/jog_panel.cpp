#include "ui/jog/jog_panel.h"

#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_dials.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSignalBlocker>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>
#include <cstdlib>
#include <qwt_counter.h>
#include <qwt_dial.h>
#include <qwt_knob.h>
#include <qwt_wheel.h>

namespace starbench::ui {
namespace {

const QString kRed = QStringLiteral("color: #c62828; font-weight: bold;");

} // namespace

JogPanel::JogPanel(JogController &controller, QWidget *parent) : QWidget(parent), controller_(controller)
{
    const hal::TurntableLimits lim = controller.limits();
    auto *layout = new QVBoxLayout(this);

    auto *step = new QComboBox(this);
    step->setObjectName(QStringLiteral("jogStep"));
    for (const JogStep &s : controller.steps())
        step->addItem(s.name);
    step->setCurrentIndex(controller.stepIndex());
    connect(step, &QComboBox::currentIndexChanged, &controller, &JogController::setStepIndex);
    auto *step_row = new QHBoxLayout;
    step_row->addWidget(new QLabel(tr("Step"), this));
    step_row->addWidget(step, 1);
    layout->addLayout(step_row);

    layout->addWidget(makeAxisBox(hal::TurntableAxis::Rotation, tr("Rotation (about sensor Y)"),
                                  lim.rotation_min_deg, lim.rotation_max_deg, rotation_));
    layout->addWidget(makeAxisBox(hal::TurntableAxis::Tilt, tr("Tilt (about sensor X)"), lim.tilt_min_deg,
                                  lim.tilt_max_deg, tilt_));

    auto *go = new QPushButton(tr("Go to targets"), this);
    go->setObjectName(QStringLiteral("jogGoTo"));
    connect(go, &QPushButton::clicked, this, [this] {
        if (controller_.moveTo({rotation_.target->value(), tilt_.target->value()}))
            rotation_.target_edited = tilt_.target_edited = false;
    });
    auto *home = new QPushButton(tr("Home"), this);
    home->setObjectName(QStringLiteral("jogHome"));
    home->setToolTip(tr("both axes to the reference position (0°, 0°)"));
    connect(home, &QPushButton::clicked, &controller_, &JogController::home);
    auto *go_row = new QHBoxLayout;
    go_row->addWidget(go, 1);
    go_row->addWidget(home);
    layout->addLayout(go_row);
    layout->addWidget(makeStarBox());

    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("jogState"));
    limit_ = new QLabel(this);
    limit_->setObjectName(QStringLiteral("jogLimit"));
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("jogMessage"));
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("color: #b71c1c;"));
    layout->addWidget(state_);
    layout->addWidget(limit_);
    layout->addWidget(message_);
    layout->addStretch(1);
    stop_box_ = makeStopBox();
    layout->addWidget(stop_box_);  // at the bottom of the dock, never scrolled away by the rest

    const struct {
        QKeySequence keys;
        hal::TurntableAxis axis;
        int direction;
    } shortcuts[] = {{QKeySequence(Qt::CTRL | Qt::Key_Right), hal::TurntableAxis::Rotation, +1},
                     {QKeySequence(Qt::CTRL | Qt::Key_Left), hal::TurntableAxis::Rotation, -1},
                     {QKeySequence(Qt::CTRL | Qt::Key_Down), hal::TurntableAxis::Tilt, +1},
                     {QKeySequence(Qt::CTRL | Qt::Key_Up), hal::TurntableAxis::Tilt, -1}};
    for (const auto &s : shortcuts) {
        auto *shortcut = new QShortcut(s.keys, this);
        shortcut->setContext(Qt::WindowShortcut);
        connect(shortcut, &QShortcut::activated, this, [this, s] { controller_.jog(s.axis, s.direction); });
    }

    connect(&controller, &JogController::statusChanged, this, &JogPanel::showStatus);
    connect(&controller, &JogController::commandRefused, message_, &QLabel::setText);
    connect(&controller, &JogController::commandAccepted, message_, &QLabel::clear);
    connect(&controller, &JogController::heldChanged, this, &JogPanel::showHeld);
    showStatus(controller.status());
}

QWidget *JogPanel::makeAxisBox(hal::TurntableAxis axis, const QString &title, double min_deg, double max_deg,
                               AxisWidgets &widgets)
{
    const QString key = axis == hal::TurntableAxis::Rotation ? QStringLiteral("Rotation") : QStringLiteral("Tilt");
    auto *box = new QGroupBox(title, this);
    auto *grid = new QGridLayout(box);

    widgets.position = new QLabel(box);
    widgets.position->setObjectName(QStringLiteral("jogPosition") + key);
    widgets.position->setFont(QFont(QStringLiteral("monospace")));
    grid->addWidget(widgets.position, 0, 0, 1, 3);

    auto *minus = new QPushButton(QStringLiteral("−"), box);
    minus->setObjectName(QStringLiteral("jogMinus") + key);
    auto *plus = new QPushButton(QStringLiteral("+"), box);
    plus->setObjectName(QStringLiteral("jogPlus") + key);
    attachHoldToSlew(minus, axis, -1);
    attachHoldToSlew(plus, axis, +1);

    // The wheel's value only counts notches: each whole notch turned is one jog step.
    // It takes no keyboard focus, so a plain arrow key can never turn it.
    widgets.wheel = new QwtWheel(box);
    widgets.wheel->setObjectName(QStringLiteral("jogWheel") + key);
    widgets.wheel->setOrientation(Qt::Horizontal);
    widgets.wheel->setRange(-1e9, 1e9);
    widgets.wheel->setSingleStep(1.0);
    widgets.wheel->setValue(0.0);
    widgets.wheel->setTotalAngle(360.0);
    widgets.wheel->setTracking(true);
    widgets.wheel->setFocusPolicy(Qt::NoFocus);
    widgets.wheel->installEventFilter(this);
    connect(widgets.wheel, &QwtWheel::valueChanged, this, [this, axis, &widgets](double value) {
        const long long n = std::llround(value) - widgets.wheel_notches;
        widgets.wheel_notches += n;
        for (long long i = 0; i < std::llabs(n); ++i)
            if (!controller_.jog(axis, n > 0 ? +1 : -1))
                break;
    });
    grid->addWidget(minus, 1, 0);
    grid->addWidget(widgets.wheel, 1, 1);
    grid->addWidget(plus, 1, 2);

    // The target reaches past the soft limits (jog_dials.h): the controller refuses it.
    const auto [entry_lo_deg, entry_hi_deg] = targetEntryRangeDeg(min_deg, max_deg);
    widgets.target = new QwtCounter(box);
    widgets.target->setObjectName(QStringLiteral("jogTarget") + key);
    widgets.target->setRange(entry_lo_deg, entry_hi_deg);
    widgets.target->setSingleStep(0.001);
    widgets.target->setIncSteps(QwtCounter::Button1, 1);
    widgets.target->setIncSteps(QwtCounter::Button2, 100);
    widgets.target->setIncSteps(QwtCounter::Button3, 1000);
    widgets.target->setValue(0.0);
    grid->addWidget(new QLabel(tr("target (°)"), box), 2, 0);
    grid->addWidget(widgets.target, 2, 1, 1, 2);

    widgets.dial = makeAngleDial(entry_lo_deg, entry_hi_deg, box);
    widgets.dial->setObjectName(QStringLiteral("jogDial") + key);
    widgets.dial->setToolTip(tr("live angle (°); soft limits %1..%2°").arg(min_deg).arg(max_deg));
    widgets.knob = makeTargetKnob(entry_lo_deg, entry_hi_deg, box);
    widgets.knob->setObjectName(QStringLiteral("jogKnob") + key);
    widgets.knob->setToolTip(
        tr("go-to target (°), 0.1° per notch; soft limits %1..%2°").arg(min_deg).arg(max_deg));
    grid->addWidget(widgets.dial, 0, 3, 3, 1);
    grid->addWidget(widgets.knob, 0, 4, 3, 1);
    grid->setColumnStretch(1, 1);
    // Knob and counter are one target: each shows what the other was set to.
    connect(widgets.knob, &QwtKnob::valueChanged, this, [this, axis, &widgets](double deg) {
        const QSignalBlocker blocker(widgets.target);
        widgets.target->setValue(deg);
        widgets.target_edited = true;
        showTarget(axis, widgets, widgets.target->value());
    });
    connect(widgets.target, &QwtCounter::valueChanged, this, [this, axis, &widgets](double deg) {
        const QSignalBlocker blocker(widgets.knob);
        widgets.knob->setValue(deg);
        widgets.target_edited = true;
        showTarget(axis, widgets, deg);
    });
    return box;
}

void JogPanel::showTarget(hal::TurntableAxis axis, AxisWidgets &widgets, double target_deg)
{
    // A target past a soft limit is shown red; "Go to targets" would be refused.
    const hal::TurntableLimits lim = controller_.limits();
    const bool rotation = axis == hal::TurntableAxis::Rotation;
    const double lo = rotation ? lim.rotation_min_deg : lim.tilt_min_deg;
    const double hi = rotation ? lim.rotation_max_deg : lim.tilt_max_deg;
    const bool outside = target_deg < lo || target_deg > hi;
    widgets.target->setStyleSheet(outside ? QStringLiteral("QLineEdit { color: #c62828; }") : QString());
}

void JogPanel::followPosition(hal::TurntableAxis axis, AxisWidgets &widgets, double position_deg)
{
    if (widgets.target_edited || widgets.target->value() == position_deg)
        return;
    const QSignalBlocker target_blocker(widgets.target);
    const QSignalBlocker knob_blocker(widgets.knob);
    widgets.target->setValue(position_deg);
    widgets.knob->setValue(position_deg);
    showTarget(axis, widgets, position_deg);
}

QWidget *JogPanel::makeStarBox()
{
    auto *box = new QGroupBox(tr("Put the star on"), this);
    auto *grid = new QGridLayout(box);
    auto *principal = new QPushButton(tr("the principal point"), box);
    principal->setObjectName(QStringLiteral("jogStarOnPrincipal"));
    if (const auto c = controller_.principalPointPx())
        principal->setToolTip(tr("pixel (%1, %2)").arg(c->x(), 0, 'f', 1).arg(c->y(), 0, 'f', 1));
    connect(principal, &QPushButton::clicked, &controller_, &JogController::starOnPrincipalPoint);
    auto *pixel = new QPushButton(tr("the clicked pixel"), box);
    pixel->setObjectName(QStringLiteral("jogStarOnPixel"));
    connect(pixel, &QPushButton::clicked, &controller_, &JogController::starOnChosenPixel);
    chosen_ = new QLabel(tr("click a pixel in the live view"), box);
    chosen_->setObjectName(QStringLiteral("jogChosenPixel"));
    connect(&controller_, &JogController::chosenPixelChanged, chosen_, [this](QPointF px) {
        chosen_->setText(tr("pixel (%1, %2)").arg(px.x(), 0, 'f', 1).arg(px.y(), 0, 'f', 1));
    });
    grid->addWidget(principal, 0, 0);
    grid->addWidget(pixel, 0, 1);
    grid->addWidget(chosen_, 1, 0, 1, 2);
    return box;
}

void JogPanel::attachHoldToSlew(QPushButton *button, hal::TurntableAxis axis, int direction)
{
    // A click jogs one step; held longer than kHoldToSlewMs the axis slews until released.
    auto *hold = new QTimer(button);
    hold->setSingleShot(true);
    hold->setInterval(kHoldToSlewMs);
    button->setToolTip(tr("click: one step; hold: slew until released"));
    connect(button, &QPushButton::pressed, hold, qOverload<>(&QTimer::start));
    connect(hold, &QTimer::timeout, this, [this, axis, direction, button] {
        if (!button->isDown())
            return;
        held_from_ = button;
        controller_.startSlew(axis, direction);
    });
    connect(button, &QPushButton::released, this, [this, hold, button] {
        hold->stop();
        if (held_from_ == button)
            controller_.stopSlew();
    });
    connect(button, &QPushButton::clicked, this, [this, axis, direction, button] {
        if (held_from_ == button) {
            held_from_ = nullptr;  // the press was held (a slew, or its refusal), not a step
            return;
        }
        controller_.jog(axis, direction);
    });
}

QWidget *JogPanel::makeStopBox()
{
    auto *box = new QWidget(this);
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *stop = new QPushButton(tr("Stop"), box);
    stop->setObjectName(QStringLiteral("jogStop"));
    connect(stop, &QPushButton::clicked, &controller_, &JogController::stop);
    auto *clear = new QPushButton(tr("Clear fault"), box);
    clear->setObjectName(QStringLiteral("jogClearFault"));
    connect(clear, &QPushButton::clicked, &controller_, &JogController::clearFault);
    clear_fault_ = clear;
    auto *estop = new QPushButton(tr("EMERGENCY STOP"), box);
    estop->setObjectName(QStringLiteral("jogEmergencyStop"));
    estop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-weight: bold; padding: 8px; }"));
    connect(estop, &QPushButton::clicked, &controller_, &JogController::emergencyStop);
    auto *stops = new QHBoxLayout;
    stops->addWidget(stop);
    stops->addWidget(clear);
    layout->addLayout(stops);
    layout->addWidget(estop);
    return box;
}

void JogPanel::showHeld(const QString &reason)
{
    const bool held = !reason.isEmpty();
    for (QWidget *w : findChildren<QWidget *>(QString(), Qt::FindDirectChildrenOnly))
        if (w != stop_box_ && w != state_ && w != limit_ && w != message_)
            w->setEnabled(!held);
    clear_fault_->setEnabled(!held);
    message_->setText(reason);
}

bool JogPanel::eventFilter(QObject *watched, QEvent *event)
{
    // A wheel turned by keys would jog on a plain arrow: only Ctrl+arrows may jog.
    const bool is_wheel = watched == rotation_.wheel || watched == tilt_.wheel;
    if (is_wheel && (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease))
        return true;
    return QWidget::eventFilter(watched, event);
}

void JogPanel::showStatus(const hal::TurntableStatus &status)
{
    rotation_.position->setText(formatTableAngle(status.position.rotation_deg));
    tilt_.position->setText(formatTableAngle(status.position.tilt_deg));
    rotation_.dial->setValue(status.position.rotation_deg);
    tilt_.dial->setValue(status.position.tilt_deg);
    followPosition(hal::TurntableAxis::Rotation, rotation_, status.position.rotation_deg);
    followPosition(hal::TurntableAxis::Tilt, tilt_, status.position.tilt_deg);
    const QString state = status.faulted ? tr("FAULT: %1").arg(QString::fromStdString(status.fault_text))
                                         : (status.moving ? tr("moving") : tr("in position"));
    if (state != state_->text()) {
        state_->setText(state);
        state_->setStyleSheet(status.faulted ? kRed : QString());
    }
    const QString limit = controller_.limitState();
    const QString limit_text = limit.isEmpty() ? tr("limits: clear") : tr("LIMIT: %1").arg(limit);
    if (limit_text != limit_->text()) {
        limit_->setText(limit_text);
        limit_->setStyleSheet(limit.isEmpty() ? QString() : kRed);
    }
}

} // namespace starbench::ui
