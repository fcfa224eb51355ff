#include "ui/report/report_checks.h"

#include "ui/report/report_format.h"

namespace starbench::ui {

ReportCell axisChecksCell(const CampaignResult &r, const std::string &prefix, const std::string &suffix)
{
    QString text;
    ReportTone tone = ReportTone::Normal;
    for (const char *axis : {"x", "y"}) {
        if (const SpecificationCheck *check = findCheck(r.checks, prefix + axis + suffix)) {
            text += (text.isEmpty() ? QString() : QStringLiteral(", "))
                    + QStringLiteral("%1 %2 (3σ %3 ≤ %4)")
                          .arg(QString::fromLatin1(axis).toUpper(), checkVerdict(*check),
                               formatArcsec(check->value_arcsec), formatArcsec(check->limit_arcsec));
            if (!check->pass)
                tone = ReportTone::Bad;
            else if (tone == ReportTone::Normal)
                tone = ReportTone::Good;
        }
    }
    return {text.isEmpty() ? QStringLiteral("—") : text, tone};
}

} // namespace starbench::ui
