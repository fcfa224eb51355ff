#pragma once

#include <utility>

class QWidget;
class QwtDial;
class QwtKnob;

namespace starbench::ui {

// The range the go-to knob and counter reach, and the dial shows: the axis's soft limits
// and a quarter of their span beyond each, so that a target past a limit can be dialled
// and is refused by the JogController with its reason, as any other refused target.
std::pair<double, double> targetEntryRangeDeg(double min_deg, double max_deg);

// A read-only dial over [lo, hi] degrees whose needle is set to the live axis angle:
// no step alignment, so its value is the readback itself, not a rounded one.
QwtDial *makeAngleDial(double lo_deg, double hi_deg, QWidget *parent);

// A knob over [lo, hi] degrees choosing a go-to target in 0.01° steps: a mouse-wheel
// notch turns it by 0.1°, a drag by as much as the pointer turns it. It takes no keyboard
// focus, like the jog wheels.
QwtKnob *makeTargetKnob(double lo_deg, double hi_deg, QWidget *parent);

} // namespace starbench::ui
