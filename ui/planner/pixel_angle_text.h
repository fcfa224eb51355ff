#pragma once

#include <optional>
#include <QString>

namespace starbench::ui {

// A plan length in pixels that technicians think of as an angle: the HSFE micro-step
// (hsfe.step_pixel_fraction, the method's 10″). It is typed as an angle and shown with its
// pixel equivalent; the pixel angle is the instrument's IFOV (pixelScaleOf, field of view
// / columns), as the method's formulas use it.

// Whether a planner field (by its --param key) is typed as an angle.
bool isTypedAsAngle(const QString &key);

// The label of such a field in the language installed ("Micro-step (″ or °)").
QString angleFieldLabel();

// Text to pixels: a number, or a fraction "a/b", with a unit: ″, ", arcsec (or none:
// arcseconds), °, deg, or px for pixels as the plan stores them. Returns the pixels, or
// sets `problem` to the reason ("not an angle: ..."); the range is core/plan's to check.
std::optional<double> parseAngleAsPixels(const QString &text, double pixel_angle_arcsec, QString &problem);

// Pixels as the angle shown for them, in arcseconds to 0.01″ ("10.04″").
QString formatPixelsAsAngle(double px, double pixel_angle_arcsec);

// The pixel equivalent shown beside the field ("= 0.2857 px").
QString pixelEquivalentText(double px);

// A field typed as an angle, with the plan's exact value kept for the text it was shown
// as: the default 1/3.5 px appears as "10.04″" and, left as it is, stays exactly 1/3.5 px
// (so a wizard's plan equals `starbench run`'s); any other text is converted.
class AngleFieldText {
public:
    AngleFieldText() = default;
    AngleFieldText(double px, double pixel_angle_arcsec);
    const QString &shownText() const { return shown_; }
    // The pixels for `text`, or nothing with `problem` set.
    std::optional<double> pixels(const QString &text, QString &problem) const;

private:
    double px_ = 0.0;
    double pixel_angle_arcsec_ = 1.0;
    QString shown_;
};

} // namespace starbench::ui
