#include "ui/jog/jog_panel.h"

#include "ui/jog/jog_controller.h"

#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>
#include <qwt_counter.h>
#include <qwt_wheel.h>

namespace starbench::ui {
namespace {

QString formatAngle(double deg)
{
    return QStringLiteral("%1°  (%2\")").arg(deg, 10, 'f', 5).arg(deg * 3600.0, 10, 'f', 1);
}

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
        controller_.moveTo({rotation_.target->value(), tilt_.target->value()});
    });
    layout->addWidget(go);

    auto *stop = new QPushButton(tr("Stop"), this);
    stop->setObjectName(QStringLiteral("jogStop"));
    connect(stop, &QPushButton::clicked, &controller, &JogController::stop);
    auto *estop = new QPushButton(tr("EMERGENCY STOP"), this);
    estop->setObjectName(QStringLiteral("jogEmergencyStop"));
    estop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-weight: bold; padding: 8px; }"));
    connect(estop, &QPushButton::clicked, &controller, &JogController::emergencyStop);
    auto *clear = new QPushButton(tr("Clear fault"), this);
    clear->setObjectName(QStringLiteral("jogClearFault"));
    connect(clear, &QPushButton::clicked, &controller, &JogController::clearFault);
    auto *stops = new QHBoxLayout;
    stops->addWidget(stop);
    stops->addWidget(clear);
    layout->addLayout(stops);
    layout->addWidget(estop);

    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("jogState"));
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("jogMessage"));
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("color: #b71c1c;"));
    layout->addWidget(state_);
    layout->addWidget(message_);
    layout->addStretch(1);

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
    connect(minus, &QPushButton::clicked, this, [this, axis] { controller_.jog(axis, -1); });
    connect(plus, &QPushButton::clicked, this, [this, axis] { controller_.jog(axis, +1); });

    // The wheel jogs by one step per notch: its value is only a notch counter.
    widgets.wheel = new QwtWheel(box);
    widgets.wheel->setObjectName(QStringLiteral("jogWheel") + key);
    widgets.wheel->setOrientation(Qt::Horizontal);
    widgets.wheel->setRange(-1e9, 1e9);
    widgets.wheel->setSingleStep(1.0);
    widgets.wheel->setValue(0.0);
    widgets.wheel->setTotalAngle(360.0);
    widgets.wheel->setTracking(false);
    connect(widgets.wheel, &QwtWheel::valueChanged, this, [this, axis, wheel = widgets.wheel](double notches) {
        const int n = static_cast<int>(std::lround(notches));
        if (n == 0)
            return;
        for (int i = 0; i < std::abs(n); ++i)
            controller_.jog(axis, n > 0 ? +1 : -1);
        const QSignalBlocker block(wheel);
        wheel->setValue(0.0);
    });
    grid->addWidget(minus, 1, 0);
    grid->addWidget(widgets.wheel, 1, 1);
    grid->addWidget(plus, 1, 2);

    widgets.target = new QwtCounter(box);
    widgets.target->setObjectName(QStringLiteral("jogTarget") + key);
    widgets.target->setRange(min_deg, max_deg);
    widgets.target->setSingleStep(0.001);
    widgets.target->setIncSteps(QwtCounter::Button1, 1);
    widgets.target->setIncSteps(QwtCounter::Button2, 100);
    widgets.target->setIncSteps(QwtCounter::Button3, 1000);
    widgets.target->setValue(0.0);
    grid->addWidget(new QLabel(tr("target (°)"), box), 2, 0);
    grid->addWidget(widgets.target, 2, 1, 1, 2);
    return box;
}

void JogPanel::showStatus(const hal::TurntableStatus &status)
{
    rotation_.position->setText(formatAngle(status.position.rotation_deg));
    tilt_.position->setText(formatAngle(status.position.tilt_deg));
    if (status.faulted)
        state_->setText(tr("<b style='color:#c62828'>FAULT: %1</b>").arg(QString::fromStdString(status.fault_text)));
    else
        state_->setText(status.moving ? tr("moving") : tr("in position"));
}

} // namespace starbench::ui
