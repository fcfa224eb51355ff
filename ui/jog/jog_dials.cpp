#include "ui/jog/jog_dials.h"

#include <cmath>
#include <qwt_dial.h>
#include <qwt_dial_needle.h>
#include <qwt_knob.h>

namespace starbench::ui {
namespace {

constexpr double kKnobStepDeg = 0.01;
constexpr unsigned kKnobStepsPerNotch = 10; // 0.1° per mouse-wheel notch
constexpr int kDialSidePx = 104;
constexpr int kKnobWidthPx = 46;

} // namespace

std::pair<double, double> targetEntryRangeDeg(double min_deg, double max_deg)
{
    const double margin_deg = 0.25 * (max_deg - min_deg);
    return {min_deg - margin_deg, max_deg + margin_deg};
}

QwtDial *makeAngleDial(double lo_deg, double hi_deg, QWidget *parent)
{
    auto *dial = new QwtDial(parent);
    dial->setReadOnly(true);
    dial->setFocusPolicy(Qt::NoFocus);
    dial->setStepAlignment(false);
    dial->setWrapping(false);
    // A gauge's arc: the lowest value bottom left, the middle (0° for symmetric limits) at the top.
    dial->setOrigin(135.0);
    dial->setScaleArc(0.0, 270.0);
    dial->setScale(lo_deg, hi_deg);
    dial->setScaleMaxMajor(6);
    dial->setScaleMaxMinor(5);
    dial->setLineWidth(2);
    dial->setFrameShadow(QwtDial::Sunken);
    dial->setNeedle(new QwtDialSimpleNeedle(QwtDialSimpleNeedle::Arrow, true, QColor(0xc6, 0x28, 0x28)));
    dial->setFixedSize(kDialSidePx, kDialSidePx);
    dial->setValue(0.0);
    return dial;
}

QwtKnob *makeTargetKnob(double lo_deg, double hi_deg, QWidget *parent)
{
    auto *knob = new QwtKnob(parent);
    knob->setFocusPolicy(Qt::NoFocus);
    knob->setScale(lo_deg, hi_deg);
    knob->setTotalSteps(static_cast<unsigned>(std::lround((hi_deg - lo_deg) / kKnobStepDeg)));
    knob->setSingleSteps(kKnobStepsPerNotch);
    knob->setPageSteps(10 * kKnobStepsPerNotch);
    knob->setStepAlignment(true);
    knob->setTotalAngle(270.0);
    knob->setScaleMaxMajor(4);
    knob->setKnobWidth(kKnobWidthPx);
    knob->setMarkerStyle(QwtKnob::Notch);
    knob->setTracking(true);
    knob->setValue(0.0);
    return knob;
}

} // namespace starbench::ui
