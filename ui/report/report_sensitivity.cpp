#include "ui/report/report_sensitivity.h"

#include "ui/plots/sensitivity_plots.h"
#include "ui/report/report_checks.h"
#include "ui/report/report_format.h"

#include <cmath>

namespace starbench::ui {
namespace {

const QString kDash = QStringLiteral("—");

QString valueOrDash(double value, QString (*format)(double))
{
    return std::isfinite(value) ? format(value) : kDash;
}

// "6", "6.5": the rung's magnitude as its limit quantities name it.
std::string quantityMagnitude(double magnitude)
{
    return QString::number(magnitude, 'g', 10).toStdString();
}

} // namespace

ReportSection sensitivitySection(const CampaignResult &r)
{
    const SensitivityResult &s = *r.sensitivity;
    ReportSection section{QStringLiteral("Sensitivity and noise equivalent angle (beyond the method)"), {}};
    section.addParagraph(QStringLiteral(
        "ECSS-E-ST-60-20C terms: sensitivity (the limiting magnitude, the faintest star detected with the stated "
        "probability) and the noise equivalent angle (NEA, the temporal noise of a star's measured position), "
        "against the star's magnitude. This procedure extends the test method; it does not come from it "
        "(docs/METHOD-NOTES.md, \"Sensitivity\")."));
    const QString level = formatNumber(s.detection_probability, 2);
    if (s.limiting_magnitude) {
        QString text = QStringLiteral("Limiting magnitude at a detection probability of %1: %2 (%3).")
                           .arg(level, formatNumber(*s.limiting_magnitude, 2), QString::fromStdString(s.limiting_note));
        ReportTone tone = ReportTone::Normal;
        if (const SpecificationCheck *check = findCheck(r.checks, "sensitivity.limiting_magnitude")) {
            text += QStringLiteral(" Limit: at least %1: %2.").arg(formatNumber(check->limit_arcsec, 2), checkVerdict(*check));
            tone = check->pass ? ReportTone::Good : ReportTone::Bad;
        }
        section.addParagraph(text, tone);
    } else {
        section.addParagraph(QStringLiteral("No limiting magnitude at a detection probability of %1: %2.")
                                 .arg(level, QString::fromStdString(s.limiting_note)),
                             ReportTone::Caution);
    }
    const double interval_level = s.magnitudes.empty() ? 0.95 : s.magnitudes.front().interval.level;
    ReportTable table{QStringLiteral("Per magnitude over %1 field positions: detections, their probability with its "
                                     "%2 % Wilson score interval, the NEA (1σ, pooled within positions) and the "
                                     "Cramér-Rao bound at the same flux and positions.")
                          .arg(s.positions)
                          .arg(formatNumber(100.0 * interval_level, 0)),
                      {QStringLiteral("Magnitude"), QStringLiteral("Detected"), QStringLiteral("Probability"),
                       QStringLiteral("Wilson interval"), QStringLiteral("NEA X (arcsec)"), QStringLiteral("NEA Y (arcsec)"),
                       QStringLiteral("NEA X (px)"), QStringLiteral("Bound X (px)"), QStringLiteral("NEA Y (px)"),
                       QStringLiteral("Bound Y (px)"), QStringLiteral("NEA limit")},
                      {}};
    for (const SensitivityAtMagnitude &m : s.magnitudes) {
        const bool below = m.detection_probability < s.detection_probability;
        table.rows.push_back({{formatNumber(m.magnitude, 2)},
                              {QStringLiteral("%1 / %2").arg(m.detected).arg(m.trials)},
                              {formatNumber(m.detection_probability, 3), below ? ReportTone::Caution : ReportTone::Normal},
                              {QStringLiteral("[%1, %2]").arg(formatNumber(m.interval.lower, 3), formatNumber(m.interval.upper, 3))},
                              {valueOrDash(m.nea_x_arcsec, formatArcsec)},
                              {valueOrDash(m.nea_y_arcsec, formatArcsec)},
                              {valueOrDash(m.nea_x_px, formatPx)},
                              {valueOrDash(m.bound_x_px, formatPx)},
                              {valueOrDash(m.nea_y_px, formatPx)},
                              {valueOrDash(m.bound_y_px, formatPx)},
                              axisChecksCell(r, "sensitivity.nea.", "@" + quantityMagnitude(m.magnitude) + "mag")});
    }
    section.addTable(std::move(table));
    if (!s.magnitudes.empty()) {
        const SensitivityResult *data = &s;
        section.addPlot(ReportPlot{QStringLiteral("Detection against magnitude"),
                                   QStringLiteral("The share of captures that found the star, with its Wilson interval, "
                                                  "the chosen detection probability and the limiting magnitude."),
                                   [data](QwtPlot &plot) { buildSensitivityDetectionPlot(plot, *data); }});
        section.addPlot(ReportPlot{QStringLiteral("NEA against magnitude"),
                                   QStringLiteral("The NEA of each axis (1σ, arcsec) and the Cramér-Rao bound beside it."),
                                   [data](QwtPlot &plot) { buildSensitivityNeaPlot(plot, *data, NeaUnit::Arcsec); }});
    }
    if (std::isnan(r.options.sensitivity.noise.psf_sigma_px) || std::isnan(r.options.sensitivity.noise.pixel_noise_e))
        section.addParagraph(QStringLiteral("No Cramér-Rao bound: the sensor's PSF width and pixel noise were not given "
                                            "(sensitivity.psf_sigma_px, sensitivity.pixel_noise_e)."),
                             ReportTone::Caution);
    else if (std::isfinite(s.reference_electrons))
        section.addParagraph(QStringLiteral("The bound assumes a PSF of σ = %1 px, %2 e⁻ of pixel noise and the star's "
                                            "flux measured at magnitude %3 (%4 e⁻), scaled by 10^(−0.4 Δm).")
                                 .arg(formatNumber(r.options.sensitivity.noise.psf_sigma_px, 2),
                                      formatNumber(r.options.sensitivity.noise.pixel_noise_e, 2),
                                      formatNumber(s.reference_magnitude, 2), formatNumber(s.reference_electrons, 0)));
    return section;
}

} // namespace starbench::ui
