#include "ui/planner/pixel_angle_text.h"

#include "ui/planner/planner_fields.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace starbench::ui {
namespace {

QString trAngle(const char *text)
{
    return QCoreApplication::translate("PlannerFields", text);
}

} // namespace

QString angleFieldLabel()
{
    return trAngle(QT_TRANSLATE_NOOP("PlannerFields", "Micro-step (″ or °)"));
}

bool isTypedAsAngle(const QString &key)
{
    return key == QLatin1String("hsfe.step_pixel_fraction");
}

std::optional<double> parseAngleAsPixels(const QString &text, double pixel_angle_arcsec, QString &problem)
{
    static const QRegularExpression pattern(QStringLiteral(R"(^\s*(.*?)\s*(″|"|''|arcsec|as|°|deg|px)?\s*$)"),
                                            QRegularExpression::CaseInsensitiveOption);
    const QRegularExpressionMatch match = pattern.match(text);
    const std::optional<double> number = match.hasMatch() ? parseRealText(match.captured(1)) : std::nullopt;
    if (!number || !(pixel_angle_arcsec > 0.0)) {
        problem =
            trAngle(QT_TRANSLATE_NOOP("PlannerFields", "not an angle: \"%1\" (arcsec as 10″, degrees as "
                                                       "0.0028°, or pixels as 0.285 px)"))
                .arg(text);
        return std::nullopt;
    }
    problem.clear();
    const QString unit = match.captured(2).toLower();
    if (unit == QLatin1String("px"))
        return *number;
    const double arcsec =
        (unit == QStringLiteral("°") || unit == QLatin1String("deg")) ? *number * 3600.0 : *number;
    return arcsec / pixel_angle_arcsec;
}

QString formatPixelsAsAngle(double px, double pixel_angle_arcsec)
{
    return QStringLiteral("%1″").arg(px * pixel_angle_arcsec, 0, 'f', 2);
}

QString pixelEquivalentText(double px)
{
    return trAngle(QT_TRANSLATE_NOOP("PlannerFields", "= %1 px")).arg(px, 0, 'f', 4);
}

AngleFieldText::AngleFieldText(double px, double pixel_angle_arcsec)
    : px_(px), pixel_angle_arcsec_(pixel_angle_arcsec), shown_(formatPixelsAsAngle(px, pixel_angle_arcsec))
{
}

std::optional<double> AngleFieldText::pixels(const QString &text, QString &problem) const
{
    if (!shown_.isEmpty() && text.trimmed() == shown_) {
        problem.clear();
        return px_;
    }
    return parseAngleAsPixels(text, pixel_angle_arcsec_, problem);
}

} // namespace starbench::ui
