#include "ui/report/report_rate.h"

#include "ui/report/report_checks.h"
#include "ui/report/report_format.h"

#include <cmath>

namespace starbench::ui {
namespace {

const QString kDash = QStringLiteral("—");

QString arcsecOrDash(double value)
{
    return std::isfinite(value) ? formatArcsec(value) : kDash;
}

} // namespace

ReportSection rateSection(const CampaignResult &r)
{
    const RateResult &rate = *r.rate;
    ReportSection section{QStringLiteral("Accuracy under angular rate (beyond the method)"), {}};
    section.addParagraph(QStringLiteral(
        "ECSS-E-ST-60-20C terms: the measurement error under angular rate, the time-tag error (the lag between the "
        "date a measurement is given for and the date it refers to) and the maximum tracking rate. Each capture is "
        "compared with where the table's readback at the capture's time tag puts the star. This procedure extends "
        "the test method; it does not come from it (docs/METHOD-NOTES.md, \"Angular rate\")."));
    if (std::isfinite(rate.lag_ms)) {
        QString text = QStringLiteral("Lag as a time offset (time tags late when positive): %1 ms, %2 % interval "
                                      "[%3, %4] ms.")
                           .arg(formatNumber(rate.lag_ms, 3), formatNumber(100.0 * rate.lag_interval_ms.level, 0),
                                formatNumber(rate.lag_interval_ms.lower, 3), formatNumber(rate.lag_interval_ms.upper, 3));
        ReportTone tone = ReportTone::Normal;
        if (const SpecificationCheck *check = findCheck(r.checks, "rate.latency_ms")) {
            text += QStringLiteral(" Limit: at most %1 ms in size: %2.")
                        .arg(formatNumber(check->limit_arcsec, 3), checkVerdict(*check));
            tone = check->pass ? ReportTone::Good : ReportTone::Bad;
        }
        section.addParagraph(text, tone);
    } else {
        section.addParagraph(QStringLiteral("No lag: too few captures, or one speed in one direction per axis."),
                             ReportTone::Caution);
    }
    QString tracking = QStringLiteral("Tracking (lost where fewer than %1 of the samples are valid):")
                           .arg(formatNumber(rate.tracking_threshold, 2));
    for (const RateTrackingLoss &t : rate.tracking)
        tracking += QStringLiteral(" about %1, %2;").arg(QString::fromStdString(t.axis), QString::fromStdString(t.note));
    tracking.chop(1);
    tracking += QLatin1Char('.');
    ReportTone tracking_tone = ReportTone::Normal;
    if (const SpecificationCheck *check = findCheck(r.checks, "rate.tracking_loss_deg_s")) {
        tracking += QStringLiteral(" Limit: tracking to at least %1 deg/s: %2.")
                        .arg(formatNumber(check->limit_arcsec, 3), checkVerdict(*check));
        tracking_tone = check->pass ? ReportTone::Good : ReportTone::Bad;
    }
    section.addParagraph(tracking, tracking_tone);

    ReportTable table{QStringLiteral("Per rate and axis: the samples tracked, the mean error on the detector's axes "
                                     "and along the star's motion (the lag), and the noise, 3σ about the fitted "
                                     "motion, all in arcsec."),
                      {QStringLiteral("Axis"), QStringLiteral("Rate (deg/s)"), QStringLiteral("Tracked"),
                       QStringLiteral("Mean X"), QStringLiteral("Mean Y"), QStringLiteral("Lag"),
                       QStringLiteral("Noise X (3σ)"), QStringLiteral("Noise Y (3σ)"), QStringLiteral("Noise limit")},
                      {}};
    for (const RateAtAxis &a : rate.rates) {
        const bool lost = a.valid_share < rate.tracking_threshold;
        table.rows.push_back({{QString::fromStdString(a.axis)},
                              {formatNumber(a.rate_deg_s, 3)},
                              {QStringLiteral("%1 / %2").arg(a.valid).arg(a.samples),
                               lost ? ReportTone::Caution : ReportTone::Normal},
                              {arcsecOrDash(a.mean_x_arcsec)},
                              {arcsecOrDash(a.mean_y_arcsec)},
                              {arcsecOrDash(a.mean_lag_arcsec)},
                              {arcsecOrDash(a.noise_x_arcsec)},
                              {arcsecOrDash(a.noise_y_arcsec)},
                              axisChecksCell(r, "rate.noise.",
                                             "@" + QString::number(a.rate_deg_s, 'g', 10).toStdString() + "deg_s")});
    }
    section.addTable(std::move(table));
    return section;
}

} // namespace starbench::ui
