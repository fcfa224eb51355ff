#include "ui/report/report_thermal.h"

#include "ui/report/report_format.h"

#include <cmath>

namespace starbench::ui {
namespace {

const QString kDash = QStringLiteral("—");

QString numberOrDash(double value, int decimals)
{
    return std::isfinite(value) ? formatNumber(value, decimals) : kDash;
}

QString intervalText(const ConfidenceInterval &i, int decimals)
{
    return std::isfinite(i.lower) && std::isfinite(i.upper)
               ? QStringLiteral("[%1, %2]").arg(formatNumber(i.lower, decimals), formatNumber(i.upper, decimals))
               : kDash;
}

// A figure's check, if a limit was given: "PASS (|v| ≤ limit)" with its tone.
ReportCell checkCell(const CampaignResult &r, const std::string &quantity, int decimals)
{
    const SpecificationCheck *check = findCheck(r.checks, quantity);
    if (!check)
        return {kDash};
    return {QStringLiteral("%1 (|%2| ≤ %3)")
                .arg(checkVerdict(*check), formatNumber(check->value_arcsec, decimals),
                     formatNumber(check->limit_arcsec, decimals)),
            check->pass ? ReportTone::Good : ReportTone::Bad};
}

} // namespace

ReportSection thermalSection(const CampaignResult &r)
{
    const ThermalResult &t = *r.thermal;
    ReportSection section{QStringLiteral("Thermal stability: bias against temperature (beyond the method)"), {}};
    section.addParagraph(QStringLiteral(
        "ECSS-E-ST-60-20C term: thermo-elastic error, the bias of the measured direction against the sensor's "
        "temperature. A chamber steps the sensor through a profile of plateaus; at each, once the sensor's "
        "temperature has settled, the star is measured at fixed field positions. This procedure extends the test "
        "method; it does not come from it (docs/METHOD-NOTES.md, \"Thermal stability\")."));
    const int level_percent = static_cast<int>(std::lround(100.0 * t.x.coefficient_interval.level));
    ReportTable fits{QStringLiteral("Per axis over %1 plateaus and %2 field positions (T0 = %3 °C): the linear fit's "
                                    "coefficient with its %4 % t interval, the quadratic fit's slope at T0 and "
                                    "curvature, and the hysteresis (down leg minus up leg at the same setpoint, %5 "
                                    "pairs) with its interval.")
                         .arg(t.plateaus.size())
                         .arg(t.positions)
                         .arg(formatNumber(t.reference_temperature_c, 2))
                         .arg(level_percent)
                         .arg(t.hysteresis_pairs),
                     {QStringLiteral("Axis"), QStringLiteral("Coefficient (arcsec/°C)"), QStringLiteral("Interval"),
                      QStringLiteral("Linear RMS (arcsec)"), QStringLiteral("Quadratic slope (arcsec/°C)"),
                      QStringLiteral("Curvature (arcsec/°C²)"), QStringLiteral("Hysteresis (arcsec)"),
                      QStringLiteral("Interval"), QStringLiteral("Coefficient limit"), QStringLiteral("Hysteresis limit")},
                     {}};
    for (const auto &[axis, a] : {std::pair<const char *, const ThermalAxis *>{"x", &t.x}, {"y", &t.y}}) {
        const std::string name(axis);
        fits.rows.push_back({{QString::fromLatin1(axis).toUpper()},
                             {numberOrDash(a->coefficient_arcsec_per_c, 4)},
                             {intervalText(a->coefficient_interval, 4)},
                             {numberOrDash(a->linear_rms_arcsec, 3)},
                             {numberOrDash(a->quadratic_slope_arcsec_per_c, 4)},
                             {numberOrDash(a->quadratic_arcsec_per_c2, 5)},
                             {numberOrDash(a->hysteresis_arcsec, 3)},
                             {intervalText(a->hysteresis_interval, 3)},
                             checkCell(r, "thermal.bias_coefficient." + name, 4),
                             checkCell(r, "thermal.hysteresis." + name, 3)});
    }
    section.addTable(std::move(fits));
    ReportTable plateaus{QStringLiteral("The profile in order: each plateau's setpoint, the sensor's mean temperature "
                                        "during its captures, its leg, and the mean bias over the positions against "
                                        "each position's first plateau."),
                         {QStringLiteral("Plateau"), QStringLiteral("Setpoint (°C)"), QStringLiteral("Sensor (°C)"),
                          QStringLiteral("Leg"), QStringLiteral("Bias X (arcsec)"), QStringLiteral("Bias Y (arcsec)")},
                         {}};
    for (const ThermalPlateau &p : t.plateaus)
        plateaus.rows.push_back({{QString::number(p.plateau)},
                                 {formatNumber(p.setpoint_c, 2)},
                                 {formatNumber(p.sensor_temperature_c, 3)},
                                 {p.down_leg ? QStringLiteral("down") : QStringLiteral("up")},
                                 {formatNumber(p.bias_x_arcsec, 3)},
                                 {formatNumber(p.bias_y_arcsec, 3)}});
    section.addTable(std::move(plateaus));
    if (t.hysteresis_pairs == 0)
        section.addParagraph(QStringLiteral("No hysteresis: no setpoint was measured on both legs of the profile."),
                             ReportTone::Caution);
    return section;
}

} // namespace starbench::ui
