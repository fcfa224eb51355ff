#include "ui/report/report_format.h"

#include <QCoreApplication>
#include <cmath>

namespace starbench::ui {

QString formatNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return std::isnan(value) ? QStringLiteral("n/a") : (value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf"));
    return QString::number(value, 'f', decimals);
}

QString formatArcsec(double value_arcsec) { return formatNumber(value_arcsec, 3); }

QString formatPx(double value_px) { return formatNumber(value_px, 4); }

QString formatInterval(const ConfidenceInterval &interval_arcsec)
{
    if (interval_arcsec.lower == interval_arcsec.upper)
        return QStringLiteral("exact");
    return QStringLiteral("[%1, %2] at %3 %")
        .arg(formatArcsec(interval_arcsec.lower), formatArcsec(interval_arcsec.upper),
             QString::number(100.0 * interval_arcsec.level, 'g', 4));
}

QString formatDegreesOfFreedom(double dof)
{
    if (std::isinf(dof))
        return QStringLiteral("inf");
    return std::fabs(dof - std::round(dof)) < 1e-9 ? QString::number(static_cast<long long>(std::llround(dof)))
                                                  : formatNumber(dof, 1);
}

QString sigmaLevelLabel(SigmaLevel level) { return QString::fromUtf8(sigmaLevelSymbol(level)); }

QString sigmaLevelText(SigmaLevel level)
{
    switch (level) {
    case SigmaLevel::One:
        return QCoreApplication::translate("SigmaLevel", "1σ");
    case SigmaLevel::Three:
        return QCoreApplication::translate("SigmaLevel", "3σ");
    case SigmaLevel::Mixed:
        return QCoreApplication::translate("SigmaLevel", "mixed");
    case SigmaLevel::Mean:
        return QCoreApplication::translate("SigmaLevel", "mean");
    }
    return {};
}

const SpecificationCheck *findCheck(std::span<const SpecificationCheck> checks, const std::string &quantity)
{
    for (const SpecificationCheck &check : checks)
        if (check.quantity == quantity)
            return &check;
    return nullptr;
}

QString checkVerdict(const SpecificationCheck &check) { return check.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL"); }

} // namespace starbench::ui
